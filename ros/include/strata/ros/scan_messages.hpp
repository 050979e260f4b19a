#pragma once
/// @file Laser lines and point clouds from ROS messages into strata's points.

#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Geometry>
#include <vector>

namespace strata::ros {

/// Appends the returns of one LaserScan line as points, mapped by `T_out_laser` from the
/// message's frame. Beam i lies at angle_min + i angle_increment in the frame's x-y plane.
/// Returns outside [range_min, range_max] of the message or [min_range, max_range] of the
/// robot's laser, and non-finite ones (REP 117: +inf no return, NaN invalid), give no point.
void append_line_points(const sensor_msgs::LaserScan& line, const Eigen::Isometry3f& T_out_laser,
                        double min_range, double max_range, std::vector<Eigen::Vector3f>& out);

/// The points of a PointCloud2 (cloud_points.hpp decodes it), mapped by `T_out_cloud`; points
/// farther than max_range or closer than min_range from the output frame's origin (the sensor)
/// are left out.
/// @throws std::invalid_argument as cloud_points(cloud, what) does.
std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& cloud,
                                          const Eigen::Isometry3f& T_out_cloud, double min_range,
                                          double max_range);

/// One named float32 field of a cloud being built.
struct CloudField {
  const char* name;
};

/// An unorganised cloud (height 1) of float32 fields, `values` point-major with one value per
/// field per point (x, y, z first by convention). @throws std::invalid_argument when the
/// value count is not a multiple of the field count.
sensor_msgs::PointCloud2 make_cloud(const std::vector<CloudField>& fields,
                                    const std::vector<float>& values);

}  // namespace strata::ros
