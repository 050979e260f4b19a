#pragma once
/// @file The messages strata_sim_node publishes, built from the simulator's state.

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Geometry>
#include <strata/robot/laser_spec.hpp>
#include <string>
#include <vector>

namespace strata_sim_node {

/// One laser line. `ranges` [m] per beam as the simulator casts them (+inf: no return within
/// max_range); returns closer than min_range become -inf (REP 117: too close to measure).
sensor_msgs::LaserScan laser_scan_msg(const strata::robot::LaserSpec& laser,
                                      const std::vector<float>& ranges, double stamp,
                                      const std::string& frame);

/// T_frame_child as a pose, and the base's velocity [m/s, rad/s] in the child frame.
nav_msgs::Odometry odometry_msg(const Eigen::Isometry3d& T_frame_child, double v, double w,
                                double stamp, const std::string& frame, const std::string& child);

geometry_msgs::TransformStamped transform_msg(const Eigen::Isometry3d& T_parent_child, double stamp,
                                              const std::string& parent, const std::string& child);

/// An unorganised cloud of x, y, z float32 points.
sensor_msgs::PointCloud2 cloud_msg(const std::vector<Eigen::Vector3f>& points, double stamp,
                                   const std::string& frame);

}  // namespace strata_sim_node
