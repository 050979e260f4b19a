#pragma once
/// @file The output folder of a run (`strata build-map`, `strata explore`), as the view and the
/// run report read it.

#include <Eigen/Core>
#include <optional>
#include <strata/data/trajectory.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/viewer/csv_table.hpp>
#include <string>
#include <vector>

namespace strata::viewer {

/// One exploration decision: a row of decisions.csv.
struct Decision {
  int decision = 0;                                     ///< Its number, from 0.
  int scan = 0;                                         ///< Index of the last scan before it.
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();  ///< Chosen viewpoint, map frame [m].
  double gain = 0.0;                                    ///< Information gain I(v).
  double cost = 0.0;                                    ///< Travel cost T(v).
  double utility = 0.0;                                 ///< u(v), paper eq. 4.
  int candidates = 0;                                   ///< Candidates evaluated.
  double seconds = 0.0;                                 ///< Compute time of the decision [s].
};

/// The path planned at a decision: an entry of paths.json.
struct PlannedPath {
  int decision = 0;
  std::vector<Eigen::Vector3d> waypoints;  ///< Map frame [m].
};

/// What a run folder holds. Only the map is required; each other part is absent (nullopt or
/// empty) when its file is.
struct RunData {
  std::string dir;
  mapping::MlsMap map;                           ///< map.mls
  std::optional<data::Trajectory> trajectory;    ///< trajectory.tum: estimated, one pose per scan
  std::optional<data::Trajectory> ground_truth;  ///< ground_truth.tum
  std::optional<CsvTable> decisions_table;       ///< decisions.csv as written (all its columns)
  std::vector<Decision> decisions;               ///< Its rows, in file order
  std::vector<PlannedPath> paths;                ///< paths.json
  std::optional<CsvTable> metrics;               ///< metrics.csv: one row per scan
};

/// The columns decisions.csv must have (more may follow).
const std::vector<std::string>& decision_columns();
/// The columns metrics.csv must have (more may follow).
const std::vector<std::string>& metrics_columns();

/// Reads a run folder: map.mls, and where present trajectory.tum, ground_truth.tum,
/// decisions.csv (header row; columns decision_columns()), paths.json
/// (`{"paths":[{"decision":0,"waypoints":[[x,y,z],...]},...]}`) and metrics.csv (header row;
/// columns metrics_columns()).
/// @throws std::runtime_error naming the folder when it is not a folder or holds no map.mls, and
/// data::ParseError naming file and line (or entry) for a malformed file.
RunData read_run(const std::string& dir);

/// Reads paths.json. @throws data::ParseError naming the file on malformed JSON or structure.
std::vector<PlannedPath> read_paths_json(const std::string& path);

}  // namespace strata::viewer
