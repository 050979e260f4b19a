#pragma once
/// @file What strata expects of a robot on ROS 1, and what strata_sim_node provides: the topics,
/// their message types and the frames (REP 103: metres, radians, x forward, y left, z up;
/// REP 105: map -> odom -> base_link). Every name can be remapped on the command line or set
/// through the nodes' private parameters; these are the defaults.
///
/// The robot (real, or strata_sim_node):
///   publishes  odom          nav_msgs/Odometry      odom -> base, also on tf
///              joint_states  sensor_msgs/JointState the pan and tilt joints' positions
///              scan          sensor_msgs/LaserScan  one line of the tilting laser, in the laser's
///                                                   link frame; tf gives base -> laser at its
///                                                   stamp
///              cloud         sensor_msgs/PointCloud2 (instead of scan lines) an assembled 3D scan
///   subscribes cmd_vel       geometry_msgs/Twist    linear.x [m/s], angular.z [rad/s]
///              joint_command sensor_msgs/JointState targets of the pan and tilt joints by name
///   parameter  robot_description                   the URDF (DESIGN.md section 6's shape)
/// strata_sim_node also publishes /clock (use_sim_time), ground_truth (nav_msgs/Odometry of the
/// base in the world frame, for evaluation only) and ~events (std_msgs/String: a fall or a
/// collision, one line each).

#include <string>

namespace strata::ros {

struct RobotTopics {
  std::string cmd_vel = "cmd_vel";
  std::string odom = "odom";
  std::string joint_states = "joint_states";
  std::string joint_command = "joint_command";
  std::string scan = "scan";
  std::string cloud = "cloud";
};

/// How the robot delivers 3D scans.
enum class ScanMode {
  lines,  ///< LaserScan lines while strata commands the pan and tilt joints line by line.
  cloud,  ///< A PointCloud2 per sweep, assembled on the robot; strata waits for the next one.
};

/// "lines", "cloud".
const char* to_string(ScanMode mode);
/// @throws std::invalid_argument naming `text` when it is neither.
ScanMode scan_mode_from_string(const std::string& text);

struct Frames {
  std::string map = "map";
  std::string odom = "odom";
  std::string base;             ///< Empty: the URDF's root link (base_link on most robots).
  std::string world = "world";  ///< The simulator's ground-truth frame.
};

}  // namespace strata::ros
