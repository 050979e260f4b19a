#include <cmath>
#include <cstring>
#include <stdexcept>
#include <strata/ros/cloud_points.hpp>
#include <strata/ros/scan_messages.hpp>
#include <string>

namespace strata::ros {

void append_line_points(const sensor_msgs::LaserScan& line, const Eigen::Isometry3f& T_out_laser,
                        double min_range, double max_range, std::vector<Eigen::Vector3f>& out) {
  const double lo = std::max<double>(min_range, line.range_min);
  const double hi = std::min<double>(max_range, line.range_max);
  for (std::size_t i = 0; i < line.ranges.size(); ++i) {
    const double r = line.ranges[i];
    if (!std::isfinite(r) || r < lo || r > hi) continue;
    const double a = line.angle_min + static_cast<double>(i) * line.angle_increment;
    if (!std::isfinite(a)) continue;  // a line with non-finite angles gives no points
    out.push_back(T_out_laser * Eigen::Vector3f(static_cast<float>(r * std::cos(a)),
                                                static_cast<float>(r * std::sin(a)), 0.0f));
  }
}

std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& cloud,
                                          const Eigen::Isometry3f& T_out_cloud, double min_range,
                                          double max_range) {
  std::vector<Eigen::Vector3f> points = cloud_points(cloud, "point cloud");
  const float lo2 = static_cast<float>(min_range * min_range);
  const float hi2 = static_cast<float>(max_range * max_range);
  std::size_t kept = 0;
  // The range is the distance from the output frame's origin (the sensor), wherever the cloud's
  // own frame lies (a cloud in base_link or odom).
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3f q = T_out_cloud * p;
    const float d2 = q.squaredNorm();
    if (d2 < lo2 || d2 > hi2) continue;
    points[kept++] = q;
  }
  points.resize(kept);
  return points;
}

sensor_msgs::PointCloud2 make_cloud(const std::vector<CloudField>& fields,
                                    const std::vector<float>& values) {
  if (fields.empty() || values.size() % fields.size() != 0) {
    throw std::invalid_argument("make_cloud: " + std::to_string(values.size()) +
                                " values are not whole points of " + std::to_string(fields.size()) +
                                " fields");
  }
  sensor_msgs::PointCloud2 c;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    sensor_msgs::PointField f;
    f.name = fields[i].name;
    f.offset = static_cast<std::uint32_t>(4 * i);
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.height = 1;
  c.width = static_cast<std::uint32_t>(values.size() / fields.size());
  c.point_step = static_cast<std::uint32_t>(4 * fields.size());
  c.row_step = c.point_step * c.width;
  c.is_bigendian = false;
  c.is_dense = true;
  c.data.resize(values.size() * 4);
  std::memcpy(c.data.data(), values.data(), c.data.size());
  return c;
}

}  // namespace strata::ros
