#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/viewer/run_folder.hpp>

namespace strata::viewer {
namespace {

namespace fs = std::filesystem;

double cell(const CsvTable& t, std::size_t row, const std::string& column,
            const std::string& path) {
  try {
    return t.number(row, column);
  } catch (const std::invalid_argument&) {
    throw data::ParseError::at_line(
        path, t.lines[row],
        "column '" + column + "': not a number: '" + t.rows[row][*t.column(column)] + "'");
  }
}

int whole(const CsvTable& t, std::size_t row, const std::string& column, const std::string& path) {
  const double v = cell(t, row, column, path);
  if (!std::isfinite(v) || v != std::floor(v) || v < 0 || v > 1e9) {
    throw data::ParseError::at_line(
        path, t.lines[row],
        "column '" + column + "': not a count: '" + t.rows[row][*t.column(column)] + "'");
  }
  return static_cast<int>(v);
}

std::vector<Decision> decisions_of(const CsvTable& t, const std::string& path) {
  require_columns(t, path, decision_columns());
  std::vector<Decision> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    Decision d;
    d.decision = whole(t, r, "decision", path);
    d.scan = whole(t, r, "scan", path);
    d.viewpoint = {cell(t, r, "x", path), cell(t, r, "y", path), cell(t, r, "z", path)};
    if (!d.viewpoint.allFinite())
      throw data::ParseError::at_line(path, t.lines[r], "the viewpoint is not finite");
    d.gain = cell(t, r, "gain", path);
    d.cost = cell(t, r, "cost", path);
    d.utility = cell(t, r, "utility", path);
    d.candidates = whole(t, r, "candidates", path);
    d.seconds = cell(t, r, "seconds", path);
    out.push_back(d);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& decision_columns() {
  static const std::vector<std::string> kColumns{
      "decision", "scan", "x", "y", "z", "gain", "cost", "utility", "candidates", "seconds"};
  return kColumns;
}

const std::vector<std::string>& metrics_columns() {
  static const std::vector<std::string> kColumns{"time",       "distance", "scans",
                                                 "viewpoints", "patches",  "coverage"};
  return kColumns;
}

std::vector<PlannedPath> read_paths_json(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data::read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw data::ParseError::in_file(path, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("paths") || !j["paths"].is_array())
    throw data::ParseError::in_file(path, "expected {\"paths\": [...]}");
  std::vector<PlannedPath> out;
  for (std::size_t i = 0; i < j["paths"].size(); ++i) {
    const nlohmann::json& e = j["paths"][i];
    const std::string where = "paths[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("decision") || !e["decision"].is_number_integer() ||
        !e.contains("waypoints") || !e["waypoints"].is_array()) {
      throw data::ParseError::in_file(path,
                                      where + ": expected {\"decision\": N, \"waypoints\": [...]}");
    }
    PlannedPath p;
    p.decision = e["decision"].get<int>();
    for (const nlohmann::json& w : e["waypoints"]) {
      if (!w.is_array() || w.size() != 3 || !w[0].is_number() || !w[1].is_number() ||
          !w[2].is_number())
        throw data::ParseError::in_file(path, where + ": a waypoint is not [x, y, z]");
      p.waypoints.emplace_back(w[0].get<double>(), w[1].get<double>(), w[2].get<double>());
    }
    out.push_back(std::move(p));
  }
  return out;
}

RunData read_run(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a run folder (no such folder)");
  const fs::path root(dir);
  const fs::path map = root / "map.mls";
  if (!fs::exists(map)) throw std::runtime_error(dir + ": not a run folder: no map.mls in it");
  RunData run;
  run.dir = dir;
  run.map = mapping::load_map(map.string());
  auto present = [&](const char* name) -> std::optional<std::string> {
    const fs::path p = root / name;
    if (!fs::exists(p)) return std::nullopt;
    return p.string();
  };
  if (const auto p = present("trajectory.tum")) run.trajectory = data::read_tum(*p);
  if (const auto p = present("ground_truth.tum")) run.ground_truth = data::read_tum(*p);
  if (const auto p = present("decisions.csv")) {
    run.decisions_table = read_csv(*p);
    run.decisions = decisions_of(*run.decisions_table, *p);
  }
  if (const auto p = present("paths.json")) run.paths = read_paths_json(*p);
  if (const auto p = present("metrics.csv")) {
    run.metrics = read_csv(*p);
    require_columns(*run.metrics, *p, metrics_columns());
    for (std::size_t r = 0; r < run.metrics->rows.size(); ++r) {
      for (const std::string& c : metrics_columns()) cell(*run.metrics, r, c, *p);
    }
  }
  return run;
}

}  // namespace strata::viewer
