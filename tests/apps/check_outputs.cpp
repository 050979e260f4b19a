// check_outputs DIR [--all]: each build-map output in DIR is absent or complete (loads, or ends
// where its header says it must). With --all, each must be present. One line per file; exit 1
// when one is broken (or missing with --all). Used by build_map_cli_test.sh after killing runs.

#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <strata/data/atomic_file.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/mapping/map_file.hpp>

#include "build_map/build_map_options.hpp"

namespace {

namespace fs = std::filesystem;

void check_ply(const std::string& bytes) {
  const std::size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos) throw std::runtime_error("no PLY header");
  std::istringstream header(bytes.substr(0, end));
  std::size_t vertices = 0, faces = 0;
  for (std::string line; std::getline(header, line);) {
    std::sscanf(line.c_str(), "element vertex %zu", &vertices);
    std::sscanf(line.c_str(), "element face %zu", &faces);
  }
  // x y z float, r g b uchar; faces are quads: a uchar count and four int indices.
  const std::size_t want = end + 11 + vertices * 15 + faces * 17;
  if (bytes.size() != want) {
    throw std::runtime_error(std::to_string(bytes.size()) + " bytes, the header says " + std::to_string(want));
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
  } else if (name == "trajectory.tum") {
    if (strata::data::read_tum(path).poses.empty()) throw std::runtime_error("no poses");
  } else if (name == "graph.g2o") {
    strata::estimation::read_g2o(path);
  } else if (name == "report.html") {
    const std::string html = strata::data::read_file(path);
    if (html.find("</html>") == std::string::npos) throw std::runtime_error("no </html>");
  } else if (name == "summary.json") {
    const nlohmann::json j = nlohmann::json::parse(strata::data::read_file(path));
    if (!j.contains("scans") || !j.contains("outputs")) throw std::runtime_error("keys missing");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: check_outputs DIR [--all]\n");
    return 2;
  }
  const bool all = argc > 2 && std::strcmp(argv[2], "--all") == 0;
  int broken = 0;
  for (const std::string& name : strata::apps::build_map_outputs()) {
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
