#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <strata/ros/scan_messages.hpp>

namespace strata::ros {

void append_line_points(const sensor_msgs::LaserScan& line, const Eigen::Isometry3f& T_out_laser,
                        double min_range, double max_range, std::vector<Eigen::Vector3f>& out) {
  const double lo = std::max<double>(min_range, line.range_min);
  const double hi = std::min<double>(max_range, line.range_max);
  for (std::size_t i = 0; i < line.ranges.size(); ++i) {
    const double r = line.ranges[i];
    if (!std::isfinite(r) || r < lo || r > hi) continue;
    const double a = line.angle_min + static_cast<double>(i) * line.angle_increment;
    out.push_back(T_out_laser * Eigen::Vector3f(static_cast<float>(r * std::cos(a)),
                                                static_cast<float>(r * std::sin(a)), 0.0f));
  }
}

namespace {

const sensor_msgs::PointField& float_field(const sensor_msgs::PointCloud2& cloud,
                                           const char* name) {
  for (const sensor_msgs::PointField& f : cloud.fields) {
    if (f.name != name) continue;
    if (f.datatype != sensor_msgs::PointField::FLOAT32) {
      throw std::invalid_argument(std::string("point cloud field '") + name + "' is not float32");
    }
    if (f.offset + 4u > cloud.point_step) {
      throw std::invalid_argument(std::string("point cloud field '") + name +
                                  "' lies outside point_step");
    }
    return f;
  }
  throw std::invalid_argument(std::string("point cloud has no field '") + name + "'");
}

}  // namespace

std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& cloud,
                                          const Eigen::Isometry3f& T_out_cloud, double min_range,
                                          double max_range) {
  if (cloud.is_bigendian) throw std::invalid_argument("big-endian point clouds are not supported");
  const std::uint32_t ox = float_field(cloud, "x").offset, oy = float_field(cloud, "y").offset,
                      oz = float_field(cloud, "z").offset;
  const std::uint64_t rows = cloud.height, cols = cloud.width;
  if (cols * cloud.point_step > cloud.row_step || rows * cloud.row_step > cloud.data.size()) {
    throw std::invalid_argument("point cloud data (" + std::to_string(cloud.data.size()) +
                                " bytes) does not hold " + std::to_string(cols) + " x " +
                                std::to_string(rows) + " points of " +
                                std::to_string(cloud.point_step) + " bytes");
  }
  std::vector<Eigen::Vector3f> out;
  out.reserve(rows * cols);
  const float lo2 = static_cast<float>(min_range * min_range);
  const float hi2 = static_cast<float>(max_range * max_range);
  for (std::uint64_t r = 0; r < rows; ++r) {
    const std::uint8_t* row = cloud.data.data() + r * cloud.row_step;
    for (std::uint64_t c = 0; c < cols; ++c) {
      const std::uint8_t* pt = row + c * cloud.point_step;
      Eigen::Vector3f p;
      std::memcpy(&p.x(), pt + ox, 4);
      std::memcpy(&p.y(), pt + oy, 4);
      std::memcpy(&p.z(), pt + oz, 4);
      if (!p.allFinite()) continue;
      const float d2 = p.squaredNorm();
      if (d2 < lo2 || d2 > hi2) continue;
      out.push_back(T_out_cloud * p);
    }
  }
  return out;
}

sensor_msgs::PointCloud2 make_cloud(const std::vector<CloudField>& fields,
                                    const std::vector<float>& values) {
  if (fields.empty() || values.size() % fields.size() != 0) {
    throw std::invalid_argument("make_cloud: " + std::to_string(values.size()) +
                                " values are not whole points of " +
                                std::to_string(fields.size()) + " fields");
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
