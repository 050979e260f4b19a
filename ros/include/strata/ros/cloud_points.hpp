#pragma once
/// @file The points of a sensor_msgs/PointCloud2.

#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace strata::ros {

/// The x, y, z (float32) of every point, in the cloud's frame, row by row; points with a
/// non-finite coordinate (a no-return) are dropped. point_step and row_step are honoured (padding
/// and other fields are skipped).
/// @throws std::invalid_argument naming `what`: a big-endian cloud, no float32 x, y or z field, a
///         field past point_step, steps that do not fit, or data shorter than height * row_step.
std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& cloud,
                                          const std::string& what);

}  // namespace strata::ros
