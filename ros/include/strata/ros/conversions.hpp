#pragma once
/// @file Eigen poses to and from ROS messages.

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>

#include <Eigen/Geometry>

namespace strata::ros {

geometry_msgs::Pose to_pose_msg(const Eigen::Isometry3d& T);
geometry_msgs::Transform to_transform_msg(const Eigen::Isometry3d& T);
/// The quaternion is normalised; a zero or non-finite one is an error.
/// @throws std::invalid_argument naming `what`.
Eigen::Isometry3d from_pose_msg(const geometry_msgs::Pose& pose, const char* what);
Eigen::Isometry3d from_transform_msg(const geometry_msgs::Transform& t, const char* what);

}  // namespace strata::ros
