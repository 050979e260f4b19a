#include "sim_messages.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <limits>
#include <strata/ros/conversions.hpp>

namespace strata_sim_node {

sensor_msgs::LaserScan laser_scan_msg(const strata::robot::LaserSpec& laser,
                                      const std::vector<float>& ranges, double stamp,
                                      const std::string& frame) {
  sensor_msgs::LaserScan m;
  m.header.stamp = ros::Time(stamp);
  m.header.frame_id = frame;
  m.angle_min = static_cast<float>(laser.min_angle);
  m.angle_max = static_cast<float>(laser.max_angle);
  m.angle_increment =
      laser.samples > 1
          ? static_cast<float>((laser.max_angle - laser.min_angle) / (laser.samples - 1))
          : 0.0f;
  // The simulator casts a line at one instant.
  m.time_increment = 0.0f;
  m.scan_time = static_cast<float>(1.0 / laser.update_rate);
  m.range_min = static_cast<float>(laser.min_range);
  m.range_max = static_cast<float>(laser.max_range);
  m.ranges = ranges;
  for (float& r : m.ranges) {
    if (std::isfinite(r) && r < m.range_min) r = -std::numeric_limits<float>::infinity();
  }
  return m;
}

nav_msgs::Odometry odometry_msg(const Eigen::Isometry3d& T, double v, double w, double stamp,
                                const std::string& frame, const std::string& child) {
  nav_msgs::Odometry m;
  m.header.stamp = ros::Time(stamp);
  m.header.frame_id = frame;
  m.child_frame_id = child;
  m.pose.pose = strata::ros::to_pose_msg(T);
  m.twist.twist.linear.x = v;
  m.twist.twist.angular.z = w;
  return m;
}

geometry_msgs::TransformStamped transform_msg(const Eigen::Isometry3d& T, double stamp,
                                              const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = ros::Time(stamp);
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform = strata::ros::to_transform_msg(T);
  return m;
}

sensor_msgs::PointCloud2 cloud_msg(const std::vector<Eigen::Vector3f>& points, double stamp,
                                   const std::string& frame) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = ros::Time(stamp);
  m.header.frame_id = frame;
  sensor_msgs::PointCloud2Modifier modifier(m);
  modifier.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                                sensor_msgs::PointField::FLOAT32, "z", 1,
                                sensor_msgs::PointField::FLOAT32);
  modifier.resize(points.size());  // height 1, width = the point count
  m.is_dense = true;               // the simulator gives no NaN points
  sensor_msgs::PointCloud2Iterator<float> x(m, "x"), y(m, "y"), z(m, "z");
  for (const Eigen::Vector3f& p : points) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x;
    ++y;
    ++z;
  }
  return m;
}

}  // namespace strata_sim_node
