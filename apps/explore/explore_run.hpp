#pragma once
/// @file What `strata explore` runs: a simulated robot in a world, the exploration loop on it,
/// and the record of the run (every scan and decision) that the outputs are written from.

#include <Eigen/Geometry>
#include <optional>
#include <strata/exploration/coverage.hpp>
#include <strata/exploration/explorer.hpp>
#include <strata/planning/mls_planner.hpp>
#include <string>
#include <vector>

#include "config/stack_config.hpp"

namespace strata::apps {

struct ExploreOptions {
  std::string world;  ///< SDF file; empty: data/worlds/indoor.sdf of the source tree.
  std::string robot;  ///< URDF file; empty: data/robots/pioneer2at.urdf.
  double x = 0.0, y = 0.0, yaw = 0.0;   ///< Start in the world [m, rad].
  std::string config;                   ///< YAML file; empty: the defaults.
  std::optional<std::string> strategy;  ///< Overrides the configuration's.
  std::optional<double> alpha;
  std::uint64_t seed = 1;  ///< Of the robot's odometry and laser noise and of the sampling.
  std::optional<int> max_scans;
  bool no_noise = false;  ///< Exact odometry and laser.
  bool quiet = false;     ///< No line per decision.
  std::string out = "out/explore";
  bool force = false;
  bool write_log = false;  ///< Also write every scan as a scan log into out/log.
};

/// The defaults of the source tree, with what the options override.
void resolve_defaults(ExploreOptions& options);

/// The configuration a run uses: the defaults, the robot's own size and sensor (footprint,
/// base height), the --config file, then the flags.
config::StackConfig explore_config(const ExploreOptions& options, const robot::RobotModel& model);

/// What the loop holds once, made one again after `source` (a --config file, ROS parameters)
/// gave the keys `given`: pipeline.traversability and planner.traversability,
/// exploration.travel.cost and planner.cost (config/tie.hpp); then a footprint width or height
/// the source gave carries over to traversability's robot_radius (half the width) and
/// robot_height where it gave neither copy of those, and MCL's update margin follows
/// traversability.
/// @throws config::ConfigError naming both keys when the source gave a tied pair two values.
void tie_explore_config(const config::KeySet& given, config::StackConfig& config,
                        const std::string& source);

/// One row of metrics.csv.
struct ScanRow {
  double time = 0, distance = 0, coverage = 0;
  int scan = 0, viewpoints = 0;
  std::size_t patches = 0;
  bool at_viewpoint = false;
  bool rebuilt = false;   ///< The map was rebuilt from the stored scans after this one.
  int loop_closures = 0;  ///< Loop-closure edges this scan added.
  std::string verdict;
  double stamp = 0;
  Eigen::Isometry3d T_map_base = Eigen::Isometry3d::Identity();       ///< Estimated (final).
  Eigen::Isometry3d T_map_base_true = Eigen::Isometry3d::Identity();  ///< The simulator's truth.
};

/// One row of decisions.csv.
struct DecisionRow {
  int decision = 0, scan = 0, candidates = 0, evaluated = 0, clusters = 0;
  bool chosen = false;
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  double gain = 0, cost = 0, utility = 0, seconds = 0;
  /// Of `seconds`: frontier clusters, travel costs, candidates, confirming the sample,
  /// information gain, planning.
  double frontier_s = 0, travel_s = 0, candidates_s = 0, confirm_s = 0, gain_s = 0, plan_s = 0;
  std::string plan_status, plan_message;
  std::vector<Eigen::Vector3d> path;
};

struct ExploreRun {
  ExploreOptions options;
  config::StackConfig config;
  exploration::ExplorationResult result;
  std::vector<ScanRow> scans;
  std::vector<DecisionRow> decisions;
  std::size_t reference_patches = 0;
  double coverage = 0.0;
  exploration::MapError map_error;
  double localization_ape = 0.0;
  double wall_seconds = 0.0;
  std::vector<std::string> written;
};

/// The files explore writes (the output folder's check for an earlier run).
const std::vector<std::string>& explore_outputs();

/// Runs the exploration and writes every output into options.out.
/// @throws std::invalid_argument / std::runtime_error (one line) on bad input, before any work
/// where it can be checked before.
ExploreRun run_explore(const ExploreOptions& options);

}  // namespace strata::apps
