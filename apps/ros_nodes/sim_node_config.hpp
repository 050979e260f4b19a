#pragma once
/// @file strata_sim_node's parameters, read from the ROS parameter server.

#include <ros/node_handle.h>

#include <cstdint>
#include <strata/ros/contract.hpp>
#include <string>

namespace strata_sim_node {

struct SimNodeConfig {
  std::string world;              ///< ~world: the SDF world file (required).
  std::string robot;              ///< ~robot: the URDF file; empty: robot_description is read.
  std::string robot_description;  ///< The URDF text, from either.
  double start_x = 0.0;           ///< ~start_x [m], world frame.
  double start_y = 0.0;           ///< ~start_y [m]
  double start_yaw = 0.0;         ///< ~start_yaw [rad]
  std::uint64_t seed = 1;         ///< ~seed: odometry and laser noise streams.
  bool noise = true;              ///< ~noise: odometry drift and laser range noise.
  double real_time_factor = 1.0;  ///< ~real_time_factor: simulated seconds per wall second.
  /// ~cmd_vel_timeout [s] of simulated time: an older cmd_vel counts as zero (diff_drive_controller
  /// has the same safety timeout, 0.5 s by default).
  double cmd_vel_timeout = 0.5;
  strata::ros::ScanMode scan_mode = strata::ros::ScanMode::lines;  ///< ~scan_mode
};

/// Reads the private parameters from `pnh` and the URDF from the file ~robot or else from the
/// robot_description parameter in `nh`'s namespace.
/// @throws std::runtime_error with one line naming the parameter: a missing ~world, a parameter
/// of the wrong type or out of range, an unreadable URDF file, no URDF at all.
SimNodeConfig read_sim_node_config(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

}  // namespace strata_sim_node
