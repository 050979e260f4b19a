#pragma once
/// @file strata_sim_node: the simulator behind the ROS topics of strata/ros/contract.hpp, as a
/// real robot of that shape publishes and subscribes them.

#include <geometry_msgs/Twist.h>
#include <ros/node_handle.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <set>
#include <strata/robot/scan_assembler.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/ros/contract.hpp>
#include <strata/sim/ray_caster.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <string>
#include <vector>

#include "sim_node_config.hpp"

namespace strata_sim_node {

/// The node. Time is its own: it advances in ticks of one laser line period (1 / update_rate of
/// the URDF's laser) and is published on /clock, so every other node runs with use_sim_time.
/// Each tick it
///   - moves the base by the latest cmd_vel (SimulatedRobot::step_velocity; a command older than
///     ~cmd_vel_timeout of simulated time counts as zero, as real bases stop without commands);
///   - moves the pan and tilt joints towards their joint_command targets at the command's
///     velocity, or the URDF's velocity limit where it gives none or more (lines mode);
///   - publishes /clock, odom + tf odom -> base, tf base -> laser link, joint_states,
///     ground_truth, and the laser line on `scan` (lines mode).
/// In cloud mode the robot owns its pan-tilt instead: once it has stood still for
/// standstill_before_sweep after being commanded to move (or after the start), it sweeps the
/// default data::TiltScanPattern, one line per tick, and publishes one PointCloud2 in the base
/// frame stamped at the sweep's end; a motion command aborts a sweep, and joint_command is
/// ignored. The cloud is latched: a client subscribing late to a standing robot still gets the
/// cloud of where it stands, and a client that has just stopped waits for one stamped after its
/// stop. A fall, collision or too steep ground leaves the robot where the simulator stopped it and
/// is reported once on ~events (again only after it has moved since).
class SimNode {
 public:
  static constexpr double standstill_before_sweep = 0.5;  ///< [s], simulated

  /// Loads the world and the robot and places it at the start pose; a URDF read from ~robot is
  /// set as robot_description.
  /// @throws std::exception with one line: an unreadable world or URDF, a robot without pan and
  /// tilt joints, a start pose that is off the ground or inside geometry.
  SimNode(const SimNodeConfig& config, ros::NodeHandle& nh, ros::NodeHandle& pnh);

  /// Ticks until ROS shuts down, sleeping tick / real_time_factor of wall time per tick.
  void run();
  /// One tick: commands in, the robot and joints moved, everything published.
  void tick();

 private:
  struct Joint {
    std::string name;
    double position = 0.0, target = 0.0, velocity = 0.0;
    double lower = 0.0, upper = 0.0, max_velocity = 0.0;
    double commanded_velocity = 0.0;  ///< Of the current move; 0: max_velocity [rad/s].
    void step(double dt);
  };
  struct Command {
    double v = 0.0, w = 0.0;
    double received = 0.0;  // simulated time
  };
  struct Sweep {
    std::vector<strata::robot::LineCommand> lines;
    std::size_t next = 0;
    strata::robot::ScanAssembler assembler;
  };

  void on_cmd_vel(const geometry_msgs::Twist& msg);
  void on_joint_command(const sensor_msgs::JointState& msg);
  void report_stop(const strata::robot::FollowResult& stop);
  std::vector<float> cast_line(double pan, double tilt);
  // Cloud mode: starts, continues or finishes (and publishes) the sweep.
  void cloud_tick(bool commanded, double t);
  void publish_state(double t, double v, double w);

  SimNodeConfig config_;
  strata::sim::RayCaster world_;
  std::unique_ptr<strata::sim::SimulatedRobot> robot_;
  strata::ros::RobotTopics topics_;
  strata::ros::Frames frames_;
  std::string laser_frame_;   // the laser's URDF link
  std::string sensor_frame_;  // the scan's frame: the link, or a child of it at the sensor pose
  Eigen::Isometry3d T_sensor_link_ = Eigen::Isometry3d::Identity();
  double dt_ = 0.0;
  Joint pan_, tilt_;
  std::optional<Command> command_;
  bool blocked_ = false;  // stopped by the world and not moved since: its event is out
  std::uint64_t lines_cast_ = 0;
  // Cloud mode.
  std::vector<strata::robot::LineCommand> pattern_lines_;
  std::optional<Sweep> sweep_;
  bool cloud_due_ = true;     // commanded to move since the last cloud (or none yet)
  double still_since_ = 0.0;  // end of the last tick with a motion command
  std::set<std::string> warned_joints_;

  ros::Publisher clock_pub_, odom_pub_, truth_pub_, joints_pub_, scan_pub_, cloud_pub_, events_pub_;
  ros::Subscriber cmd_sub_, joint_sub_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace strata_sim_node
