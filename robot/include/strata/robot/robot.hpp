#pragma once
/// @file What the exploration loop sees of a robot, real or simulated (DESIGN.md section 6).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <strata/data/scan.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/robot/robot_model.hpp>
#include <string>

namespace strata::robot {

/// Why a path segment ended.
enum class StopReason {
  reached,    ///< At the goal.
  fall,       ///< A wheel went over a drop higher than the step limit, or lost the ground.
  collision,  ///< The body met geometry (or an edge higher than the step limit).
  too_steep,  ///< The terrain ahead is steeper than the robot can climb.
};

/// "reached", "fall", "collision", "too_steep".
const char* to_string(StopReason reason);

/// Which way the robot faces while it drives a segment: backwards it retraces where it came from
/// without turning round, as a robot backs out of a dead end.
enum class Direction { forward, backward };

/// Outcome of following a path segment.
struct FollowResult {
  StopReason reason = StopReason::reached;
  double distance = 0.0;  ///< Distance driven along the segment, by odometry [m].
  double progress = 0.0;  ///< distance / segment length, in [0, 1].
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();  ///< Odometry at the stop.
  std::string detail;  ///< One line: what was hit or where the robot fell.
};

/// A 3D scan with the poses it was taken at.
struct RobotScan {
  /// Points in the sensor frame (RobotModel::T_base_sensor); T_world_sensor is the odometry
  /// estimate T_odom_base * T_base_sensor, the stamp the scan's end [s].
  data::Scan scan;
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
};

/// A ground robot with a pan-tilt laser. Poses are in the odometry frame (its origin is where the
/// robot started). Not thread-safe.
class Robot {
 public:
  virtual ~Robot() = default;

  virtual const RobotModel& model() const = 0;
  /// Current odometry estimate T_odom_base: x, y and yaw integrated from the wheels; roll and
  /// pitch measured against gravity (an IMU), which the exploration loop's pipeline relies on
  /// (MappingPipelineParams::tilt_from_odometry).
  virtual Eigen::Isometry3d odometry() const = 0;
  /// Robot clock [s].
  virtual double time() const = 0;
  /// Stands still, sweeps the laser through `pattern` (commanding the pan and tilt joints line
  /// by line) and assembles the lines by forward kinematics. Only the pattern's pan count and
  /// tilt sweep are used; beams, field of view and range are the laser's own (scan_pattern_for).
  /// @throws std::invalid_argument when the pattern does not fit the joint limits.
  virtual RobotScan take_scan(const data::TiltScanPattern& pattern) = 0;
  /// Turns towards `goal_odom` (x, y in the odometry frame) and drives there in a straight line;
  /// backwards it turns its rear towards the goal instead. Stops early on a fall, a collision or
  /// too steep terrain and says so.
  virtual FollowResult follow_segment(const Eigen::Vector2d& goal_odom,
                                      Direction direction = Direction::forward) = 0;
};

}  // namespace strata::robot
