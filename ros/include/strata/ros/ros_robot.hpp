#pragma once
/// @file A robot::Robot over ROS 1 topics and tf (contract.hpp): a real robot, or strata_sim_node.

#include <functional>
#include <memory>
#include <stdexcept>
#include <strata/robot/robot.hpp>
#include <strata/ros/contract.hpp>
#include <string>

namespace ros {
class NodeHandle;
}

namespace strata::ros {

struct RosRobotParams {
  RobotTopics topics;
  Frames frames;
  ScanMode scan_mode = ScanMode::lines;
  /// Odometry from the `odom` topic; false: from tf odom -> base (robots that publish only tf).
  bool odometry_from_topic = true;
  /// An optional topic (std_msgs/String) on which the robot reports why it stopped: a line that
  /// starts with "fall", "collision" or "too_steep" ends the segment with that reason
  /// (strata_sim_node's ~events; a real robot's cliff sensor or bumper). Empty: none.
  std::string events_topic;
  double speed = 0.3;              ///< Commanded driving speed [m/s].
  double turn_rate = 0.6;          ///< Commanded turning rate [rad/s].
  double heading_gain = 2.0;       ///< Turn rate per heading error while driving [1/s].
  double yaw_tolerance = 0.01;     ///< A turn in place ends this close to the heading [rad].
  double goal_tolerance = 0.01;    ///< A segment ends this close to its end [m].
  double joint_tolerance = 0.005;  ///< A laser joint counts as there within this [rad].
  /// A segment ends ("collision") when the robot moved or turned less than stall_distance /
  /// stall_angle in this much robot time while commanded [s].
  double stall_time = 3.0;
  double stall_distance = 0.02;  ///< [m]
  double stall_angle = 0.02;     ///< [rad]
  /// Wall-clock seconds to wait for a message or a transform before giving up with an error
  /// that names it: a topic nobody publishes, a tf frame that never arrives, a stopped clock.
  double message_timeout = 10.0;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const RosRobotParams& params);

/// A wait for the robot ended by RosRobot::interrupt_requested.
class RobotInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The robot model from a URDF on the parameter server, as ROS robots publish it.
/// @throws std::runtime_error naming the parameter when it is missing or not a string, and the
/// model loader's one-line error when the URDF is not of DESIGN.md section 6's shape.
robot::RobotModel model_from_parameter(::ros::NodeHandle& nh,
                                       const std::string& parameter = "robot_description");

/// Drives by cmd_vel with the robot's own odometry as feedback, and takes 3D scans by commanding
/// the pan and tilt joints line by line and assembling the LaserScan lines through tf (or by
/// waiting for the next assembled PointCloud2). Its callbacks run on a spinner of its own, so
/// the caller need not spin. Poses are in the robot's odometry frame. Not thread-safe.
class RosRobot final : public robot::Robot {
 public:
  /// Subscribes and waits (message_timeout) for the first odometry and joint state.
  /// @throws std::invalid_argument on bad params; std::runtime_error naming the topic or frame
  /// that did not arrive.
  RosRobot(::ros::NodeHandle& nh, robot::RobotModel model, const RosRobotParams& params = {});
  ~RosRobot() override;
  RosRobot(const RosRobot&) = delete;
  RosRobot& operator=(const RosRobot&) = delete;

  const robot::RobotModel& model() const override;
  Eigen::Isometry3d odometry() const override;
  /// ROS time (the simulator's /clock under use_sim_time) [s].
  double time() const override;
  /// @throws std::runtime_error when the joints, a line or its transform do not arrive in time.
  robot::RobotScan take_scan(const data::TiltScanPattern& pattern) override;
  /// Turns in place towards the goal, then drives with heading correction; stops on reaching
  /// it, a stall (no progress for stall_time: "collision"), a time limit, or a reason on the
  /// events topic. @throws std::runtime_error when odometry stops arriving.
  robot::FollowResult follow_segment(const Eigen::Vector2d& goal_odom,
                                     robot::Direction direction) override;

  /// Asked while waiting for messages; true ends the wait with RobotInterrupted (a node's
  /// Ctrl-C, when the robot behind the topics may be gone already).
  std::function<bool()> interrupt_requested;

  /// The base frame in use (params.frames.base, or the URDF's root link).
  const std::string& base_frame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata::ros
