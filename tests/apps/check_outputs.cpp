// check_outputs DIR [--all] [--explore]: each build-map output (with --explore: each explore
// output) in DIR is absent or complete (loads, or ends where its header says it must). With
// --all, each must be present. One line per file; exit 1 when one is broken (or missing with
// --all). Used by build_map_cli_test.sh and explore_cli_test.sh after killing runs.

#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/viewer/csv_table.hpp>
#include <strata/viewer/run_folder.hpp>
#include <string>

#include "build_map/build_map_options.hpp"
#include "explore/explore_run.hpp"

namespace {

namespace fs = std::filesystem;

void check_ply(const std::string& bytes) {
  const std::size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos)
    throw std::runtime_error("no PLY header");
  std::istringstream header(bytes.substr(0, end));
  std::size_t vertices = 0, faces = 0;
  for (std::string line; std::getline(header, line);) {
    std::sscanf(line.c_str(), "element vertex %zu", &vertices);
    std::sscanf(line.c_str(), "element face %zu", &faces);
  }
  // x y z float, r g b uchar; faces are quads: a uchar count and four int indices.
  const std::size_t want = end + 11 + vertices * 15 + faces * 17;
  if (bytes.size() != want) {
    throw std::runtime_error(std::to_string(bytes.size()) + " bytes, the header says " +
                             std::to_string(want));
  }
}

void check_png(const std::string& bytes) {
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  static const char kEnd[] = "IEND\xae\x42\x60\x82";
  if (bytes.size() < 20 || bytes.compare(0, 8, kSignature, 8) != 0 ||
      bytes.compare(bytes.size() - 8, 8, kEnd, 8) != 0) {
    throw std::runtime_error("not a PNG that ends in IEND");
  }
}

void check(const fs::path& p, const std::string& name) {
  const std::string path = p.string();
  if (name == "map.mls") {
    strata::mapping::load_map(path);
  } else if (name == "map.ply") {
    check_ply(strata::data::read_file(path));
  } else if (name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0) {
    check_png(strata::data::read_file(path));
  } else if (name == "trajectory.tum" || name == "ground_truth.tum") {
    if (strata::data::read_tum(path).poses.empty()) throw std::runtime_error("no poses");
  } else if (name == "metrics.csv" || name == "decisions.csv") {
    const strata::viewer::CsvTable t = strata::viewer::read_csv(path);
    strata::viewer::require_columns(t, path,
                                    name == "metrics.csv" ? strata::viewer::metrics_columns()
                                                          : strata::viewer::decision_columns());
    const std::string bytes = strata::data::read_file(path);
    if (bytes.empty() || bytes.back() != '\n')
      throw std::runtime_error("does not end with a whole line");
  } else if (name == "paths.json") {
    strata::viewer::read_paths_json(path);
  } else if (name == "graph.g2o") {
    strata::estimation::read_g2o(path);
  } else if (name == "report.html") {
    const std::string html = strata::data::read_file(path);
    if (html.find("</html>") == std::string::npos) throw std::runtime_error("no </html>");
  } else if (name == "summary.json") {
    const nlohmann::json j = nlohmann::json::parse(strata::data::read_file(path));
    const bool explore = j.contains("terminated_reason");
    if (!j.contains("scans") || !(explore || j.contains("outputs")))
      throw std::runtime_error("keys missing");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: check_outputs DIR [--all] [--explore]\n");
    return 2;
  }
  bool all = false, explore = false;
  for (int i = 2; i < argc; ++i) {
    all = all || std::strcmp(argv[i], "--all") == 0;
    explore = explore || std::strcmp(argv[i], "--explore") == 0;
  }
  int broken = 0;
  for (const std::string& name :
       explore ? strata::apps::explore_outputs() : strata::apps::build_map_outputs()) {
    const fs::path p = fs::path(argv[1]) / name;
    if (!fs::exists(p)) {
      std::printf("%s: absent\n", name.c_str());
      broken += all;
      continue;
    }
    try {
      check(p, name);
      std::printf("%s: complete\n", name.c_str());
    } catch (const std::exception& e) {
      std::printf("%s: BROKEN: %s\n", name.c_str(), e.what());
      ++broken;
    }
  }
  return broken ? 1 : 0;
}
