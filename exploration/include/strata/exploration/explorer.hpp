#pragma once
/// @file The exploration loop (DESIGN.md section 5, paper section 3): scan, decide, plan, drive
/// with scans on the way, localize and insert every scan through the mapping pipeline, re-validate
/// and replan, until no candidate viewpoint is left.

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/exploration/exploration_params.hpp>
#include <strata/exploration/viewpoint_selector.hpp>
#include <strata/planning/mls_planner.hpp>
#include <strata/robot/robot.hpp>
#include <string>
#include <vector>

namespace strata::exploration {

/// How the loop drives and when it scans.
struct LoopParams {
  /// On the way to a viewpoint the robot stops for a 3D scan every this many metres [m] while
  /// it drives over ground that is not yet explored (DESIGN.md 5: consecutive scans overlap
  /// enough to register).
  double scan_interval = 2.0;
  /// The same over explored ground [m]; 0: no scan there. The map already holds most of what
  /// such a scan sees, but without it odometry drifts unchecked: the simulator's default heading
  /// noise (1 deg/m) puts the robot 0.14 m off its path after 4 m and 0.9 m after 10 m, more
  /// than a door leaves.
  double explored_scan_interval = 2.0;
  /// Between 3D scans the robot localizes every this many metres [m] from one laser line
  /// (the scan pattern's first pan at tilt 0, looking ahead), weighed by MCL against the map
  /// (MappingPipeline::localize): nothing is inserted, but odometry's drift no longer grows
  /// unchecked from one 3D scan to the next. 0: odometry alone between 3D scans.
  double localize_interval = 0.5;
  int max_scans = 200;      ///< The run ends after this many scans ("max scans").
  int max_decisions = 200;  ///< ...or this many decisions ("max decisions").
  /// A viewpoint is dropped on the way when a scan leaves it less than this share of the gain
  /// it had when chosen ("useless"); the loop then chooses anew.
  double useless_gain_ratio = 0.2;
  /// The way left to a viewpoint must get shorter by `min_progress` [m] from scan to scan; after
  /// `max_stalls` scans on the way without it the viewpoint counts as failed and the loop
  /// chooses anew (a replanned route leading back where the robot scanned before comes back
  /// after every scan: 132 scans at one place on indoor.sdf with 4 m between scans). 0: off.
  int max_stalls = 2;
  double min_progress = 0.5;
  /// Candidates closer than this to a place the robot scanned from are left out of later
  /// decisions [m]: a second scan there would see what the first saw.
  double blocked_radius = 0.3;
  /// The same around a viewpoint that no path reached, or where the robot met too steep
  /// ground [m]: the candidates near it mostly sit behind the same obstacle.
  double failed_radius = 1.0;
  /// Chosen viewpoints that fail (no plan, or the robot stopped) before the loop gives up on
  /// the decision and ends ("stuck").
  int max_failures_per_decision = 8;
  /// Where no plan can start because the footprint does not fit at the robot's pose (a door
  /// whose frame the map's cells put a few centimetres too close), the robot backs out along
  /// the way it came, up to this far [m], to the nearest place with room to turn. 0: never.
  double back_out_distance = 2.0;
  /// Back-outs allowed between two viewpoints reached.
  int max_back_outs = 3;
  /// The ground under the robot is entered into every scan as measured points; the laser
  /// cannot see it, and the robot stands there. > 0: over a disc of this radius around the
  /// base [m]; 0: over the footprint (planner.footprint's length x width), and around it out to
  /// the half diagonal plus one cell only where the map holds that ground already
  /// (over_mapped_ground), so that a stop beside a drop enters no ground over it. With the
  /// first scan a disc reaches out to where the lowest laser line meets level ground (the robot
  /// is assumed to start on level ground that far; nothing closer could be seen): this radius,
  /// or 0: the footprint's half diagonal plus one cell, at least.
  double stand_radius = 0.0;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const LoopParams& params);

/// The planner as the loop uses it: 0.25 s per query. On the kept roadmap a query that succeeds
/// takes milliseconds; one that does not (a door the roadmap has no poses in) would only burn
/// the rest of the time before the loop follows the Dijkstra path instead.
planning::PlannerParams loop_planner_defaults();

/// Everything the loop runs with.
struct ExplorerParams {
  ExplorationParams exploration;
  LoopParams loop;
  planning::PlannerParams planner = loop_planner_defaults();
  estimation::MappingPipelineParams pipeline;
};

/// Empty when usable, otherwise a one-line description of the first bad value; also when
/// planner.traversability and pipeline.traversability, or exploration.travel.cost and
/// planner.cost, differ (the loop holds one of each).
std::string validate(const ExplorerParams& params);

/// The planner's footprint and robot height from the robot's collision geometry (its bounding
/// box, centred on the base), so any URDF of DESIGN.md section 6's shape plans with its own size.
planning::Footprint footprint_of(const robot::RobotModel& model,
                                 const planning::Footprint& base = {});

/// `base` fitted to a robot: the planner's footprint (footprint_of), the robot radius and
/// height of traversability (in the planner's and the pipeline's copy) and the pipeline's base
/// height above the ground contact.
ExplorerParams params_for(const robot::RobotModel& model, const ExplorerParams& base);
/// The defaults fitted to a robot.
ExplorerParams params_for(const robot::RobotModel& model);
/// What `strata explore` runs a robot with: params_for() with loop closures off (README
/// "Exploring"), the roll and pitch from odometry (robot::Robot::odometry measures them against
/// gravity) and insertion out to the laser's range.
ExplorerParams explore_defaults(const robot::RobotModel& model);
/// MCL's update margin (MclParams::update_margin_cells) widened to at least as far as a map
/// change moves the pipeline's traversability: MCL then refreshes its candidate patches there.
/// params_for() calls it; so must whoever changes the traversability after it.
void widen_mcl_margin(estimation::MappingPipelineParams& pipeline);

/// Points of level ground under the robot over its footprint (length x width, centred on the
/// base), in the sensor frame: what the loop enters into each scan of the ground the laser
/// cannot see (LoopParams::stand_radius 0). A grid of half the cell side `res` [m], so that
/// every cell under the footprint gets points wherever the map's grid lies; none beyond it.
std::vector<Eigen::Vector3f> ground_under_footprint(const robot::RobotModel& model,
                                                    const planning::Footprint& footprint,
                                                    double res);
/// The same over a disc of `radius` [m] around the base.
std::vector<Eigen::Vector3f> ground_disc(const robot::RobotModel& model, double radius, double res);
/// The footprint's half diagonal plus one cell `res` [m]: how far the robot sweeps turning in
/// place, with the cell a point of its edge may touch.
double turning_reach(const planning::Footprint& footprint, double res);
/// Ground points as ground_under_footprint's, around the footprint out to turning_reach: the
/// ground the robot sweeps turning in place, which the laser cannot see either.
std::vector<Eigen::Vector3f> ground_around_footprint(const robot::RobotModel& model,
                                                     const planning::Footprint& footprint,
                                                     double res);
/// Those of `points` (sensor frame) that land, at `T_map_sensor`, in a cell of `map` holding a
/// patch within `max_dz` [m] of them in height: ground the map has already. Entered around the
/// footprint, they firm up what was seen but add no cell beside the robot, which may stand at
/// a drop (a disc entered whole moved the map's edge out by up to 0.2 m at each stop beside
/// the campus's edge, so that the next stop could come closer; after 670 scans the robot
/// fell off it).
std::vector<Eigen::Vector3f> over_mapped_ground(const mapping::MlsMap& map,
                                                const Eigen::Isometry3d& T_map_sensor,
                                                const std::vector<Eigen::Vector3f>& points,
                                                double max_dz);

/// One scan of the run, as reported to the caller.
struct ScanEvent {
  int scan = 0;               ///< Its number, from 0.
  double time = 0.0;          ///< Robot clock [s].
  double distance = 0.0;      ///< Travelled so far, by odometry [m].
  int viewpoints = 0;         ///< Viewpoints reached so far.
  bool at_viewpoint = false;  ///< Taken at a viewpoint (or the start), not on the way.
  const estimation::ScanReport* report = nullptr;  ///< The pipeline's account.
  /// What the pipeline was given: the points in the sensor frame (the robot's scan and the
  /// ground under it), the odometry and the sensor mount.
  const estimation::ScanInput* input = nullptr;
};

/// One localization from a laser line between 3D scans (LoopParams::localize_interval).
struct LocalizeEvent {
  const estimation::LocalizeReport* report = nullptr;  ///< The pipeline's account.
  const estimation::ScanInput* input = nullptr;        ///< The line as the pipeline got it.
};

/// One decision of the run.
struct DecisionEvent {
  int decision = 0;  ///< Its number, from 0.
  int scan = 0;      ///< The last scan before it.
  /// The selector's decision; its `chosen` is the viewpoint taken (nullopt: none left).
  const Decision* decision_data = nullptr;
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();  ///< Chosen, map frame [m].
  planning::PlanResult plan;  ///< The path planned to it (empty when planning failed).
  double seconds = 0.0;       ///< Compute of the decision and the plan [s].
};

struct ExplorationResult {
  /// "no candidates" (finished by itself), "max scans", "max decisions", "stuck" (every chosen
  /// viewpoint failed, or no traversable ground under the robot's estimate), "fall",
  /// "collision", "interrupted", "robot error" (a std::runtime_error after the first scan: the
  /// robot stopped answering, or a step of the loop failed; `detail` holds its message, the
  /// rest what was explored until then).
  std::string terminated_reason;
  std::string detail;     ///< One line on what ended it, where there is more to say.
  double distance = 0.0;  ///< By odometry [m].
  int viewpoints = 0, scans = 0, decisions = 0, falls = 0, collisions = 0, replans = 0;
  int back_outs = 0;  ///< Times the robot backed out of a place no plan could start from.
  /// Viewpoints given up on the way because the path left to them did not get shorter over two
  /// scans (a replanned route leading back where the robot had been).
  int stalled_goals = 0;
  /// Scans whose tilt registration found more than 3 degrees off the odometry's
  /// (estimation::ScanReport::tilt_disagreement): odometry that does not measure roll and pitch.
  int tilt_disagreements = 0;
  /// 3D scans registered from a guess turned about the vertical after the first registration
  /// was rejected (estimation::AcceptanceParams::retry_heading_steps).
  int turned_registrations = 0;
  /// 3D scans registered with a direction held at the guess for lack of support
  /// (estimation::RefineParams::min_direction_support).
  int held_registrations = 0;
  /// Localizations from a laser line between 3D scans (LoopParams::localize_interval), and
  /// those whose estimate was taken.
  int localizations = 0, localizations_applied = 0;
  std::vector<double> decision_seconds;  ///< Compute per decision (choice and plan) [s].
  /// Every computation of the loop (pipeline, decisions, plans) [s]; not the robot's own time
  /// (driving, and taking a scan: the laser's sweep, or the simulator's ray casting).
  double compute_seconds = 0.0;
  std::vector<Eigen::Vector3d> viewpoints_chosen;  ///< Map frame, in order.
  std::vector<Eigen::Vector3d> scan_positions;     ///< Map frame (the pipeline's estimate).
  std::vector<Eigen::Vector3d> odometry_path;      ///< Where the robot drove, map frame.
};

/// Runs the exploration loop on a robot. Owns the mapping pipeline, the explored / frontier
/// layer and the planner (both attached to the pipeline). Not thread-safe.
class Explorer {
 public:
  /// @throws std::invalid_argument when validate(params) reports a problem or the robot cannot
  /// scan the pattern.
  Explorer(robot::Robot& robot, const ExplorerParams& params = {});
  ~Explorer();
  Explorer(const Explorer&) = delete;
  Explorer& operator=(const Explorer&) = delete;

  std::function<void(const ScanEvent&)> on_scan;          ///< After every scan.
  std::function<void(const DecisionEvent&)> on_decision;  ///< After every decision.
  std::function<void(const LocalizeEvent&)> on_localize;  ///< After every localization.
  /// Asked between steps; true ends the run ("interrupted") after the current step.
  std::function<bool()> stop_requested;

  /// Explores until no candidate is left or a limit, a fall, a collision or stop_requested
  /// ends it. An Explorer explores once: its map, layers and pose are that run's.
  /// @throws std::runtime_error when the robot does not stand on traversable ground after the
  /// first scan (nothing can be planned from there); std::logic_error when called again.
  ExplorationResult run();

  const estimation::MappingPipeline& pipeline() const;
  const ExplorationLayer& layer() const;
  const planning::MlsPlanner& planner() const;
  const ExplorerParams& params() const { return params_; }
  /// The robot's pose in the map frame by the pipeline's estimate and odometry since.
  Eigen::Isometry3d T_map_base() const;

 private:
  struct Impl;
  ExplorerParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata::exploration
