#pragma once
// Internal: the state of the exploration loop, shared by explorer.cpp (scans, decisions, driving)
// and explorer_paths.cpp (the plans to a viewpoint and the back-out).

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <strata/exploration/explorer.hpp>
#include <string>
#include <vector>

namespace strata::exploration::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// OMPL's path counts as a detour when it is longer than this many times the patch path plus
// the slack [m] (turning room and smoothing make a good path somewhat longer).
constexpr double kDetourFactor = 1.5;
constexpr double kDetourSlack = 2.0;

inline double yaw_of(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x = T.linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace strata::exploration::detail

namespace strata::exploration {

struct Explorer::Impl {
  robot::Robot& robot;
  const ExplorerParams& params;
  estimation::MappingPipeline pipeline;
  ExplorationLayer layer;
  ViewpointSelector selector;
  std::unique_ptr<planning::MlsPlanner> planner;
  // The same without the footprint's clearance (when it has one): the way through where the
  // clearance leaves none, a door the map shows narrower than it is, or a start close to a wall.
  // Built when a plan needs it and kept while the goal it planned is followed: kept current
  // after every scan it cost as much as the planner itself, for a few decisions in a run.
  std::unique_ptr<planning::MlsPlanner> close_planner;
  std::vector<Eigen::Vector3f> stand_points;  // the ground under the robot, sensor frame
  std::vector<Eigen::Vector3f> start_points;  // the same out to the laser's blind radius
  std::vector<Eigen::Vector3f> rim_points;    // around the footprint, where the map has ground
  ExplorationResult result;                   // its scan_positions are the places scanned from
  bool ran = false;                           // run() was called (an Explorer explores once)
  std::vector<Eigen::Vector3d> failed;        // viewpoints no path reached
  bool interrupted = false;

  Impl(robot::Robot& r, const ExplorerParams& p);

  Eigen::Isometry3d T_map_base() const { return pipeline.T_map_odom() * robot.odometry(); }
  Eigen::Vector3d ground_point(const Eigen::Isometry3d& T) const {
    return T * Eigen::Vector3d(0.0, 0.0, robot.model().ground_z());
  }

  std::vector<Eigen::Vector3d> track_odom;  // where the robot drove, odometry frame
  int backouts = 0;                         // since the last viewpoint reached

  void track_odometry() {
    result.odometry_path.push_back(T_map_base().translation());
    track_odom.push_back(robot.odometry().translation());
  }

  // A 3D scan, localized and inserted through the pipeline; on_scan is told.
  void scan(bool at_viewpoint);
  // One laser line, looking ahead, for MCL between 3D scans (LoopParams::localize_interval).
  data::TiltScanPattern line_pattern;
  void localize();

  std::function<void(const ScanEvent&)> on_scan;
  std::function<void(const DecisionEvent&)> on_decision;
  std::function<void(const LocalizeEvent&)> on_localize;
  std::function<bool()> stop_requested;

  // One decision and a path to its viewpoint; false when nothing is left to explore.
  struct Goal {
    Eigen::Vector3d viewpoint;
    double yaw = 0.0;
    double gain = 0.0;
    std::vector<Eigen::Vector3d> waypoints;
    planning::MlsPlanner* planner = nullptr;  // the one that planned the waypoints
  };
  std::optional<Goal> decide(int& failures);
  // The planner's parameters, with the pipeline's traversability margins (the layer both read).
  planning::PlannerParams planner_params() const {
    planning::PlannerParams pp = params.planner;
    pp.traversability = params.pipeline.traversability;
    return pp;
  }
  // Whether the planner's footprint has a clearance, so that a planner without it may find
  // more; close_planner, built now if need be; and dropped (detached) once no goal uses it.
  bool has_close_planner() const { return params.planner.footprint.clearance > 0.0; }
  planning::MlsPlanner& close_planner_now();
  void drop_close_planner();
  // The plan from the robot at T to the goal's viewpoint: plan_to with the clearance, and where
  // that finds none, without it; sets goal.planner to the one that planned it.
  planning::PlanResult plan_goal(Goal& goal, const Eigen::Isometry3d& T,
                                 const std::vector<Eigen::Vector3d>& along, int failures);
  planning::PlanResult plan_to(planning::MlsPlanner& pl, const Eigen::Vector3d& start, double yaw,
                               const Eigen::Vector3d& goal,
                               const std::vector<Eigen::Vector3d>& along, int failures,
                               bool unchecked_turn);
  // Drives to the goal, scanning on the way; true when it got there.
  bool drive(Goal& goal);
  // The way left to a goal, shortest so far, and the scans since it last got shorter.
  struct Progress {
    double best_left = 0.0;
    int stalls = 0;
  };
  // After a scan on the way to `goal` (waypoint `next` ahead): whether to go on. Re-validates
  // (and may replan) the rest of the path against the changed map, setting goal.waypoints and
  // next; false when the goal became useless or unreachable, its replan a detour, or the way
  // left stopped getting shorter (LoopParams::max_stalls).
  bool keep_after_scan(Goal& goal, std::size_t& next, Progress& progress);
  bool back_out();
  bool scan_due(double since_scan) const;
  bool still_useful(const Goal& goal);
  void end(const std::string& reason, const std::string& detail = {}) {
    result.terminated_reason = reason;
    result.detail = detail;
  }
};

}  // namespace strata::exploration
