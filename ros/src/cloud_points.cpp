#include <cmath>
#include <cstring>
#include <stdexcept>
#include <strata/ros/cloud_points.hpp>

namespace strata::ros {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "cloud_points reads little-endian clouds");

std::uint32_t float32_offset(const sensor_msgs::PointCloud2& cloud, const char* name,
                             const std::string& what) {
  for (const sensor_msgs::PointField& f : cloud.fields) {
    if (f.name != name) continue;
    if (f.datatype != sensor_msgs::PointField::FLOAT32) {
      throw std::invalid_argument(what + ": field " + name + " has PointField datatype " +
                                  std::to_string(f.datatype) + ", not FLOAT32 (7)");
    }
    // 64-bit sums: offsets and steps are untrusted 32-bit values.
    if (std::uint64_t(f.offset) + 4 > cloud.point_step) {
      throw std::invalid_argument(what + ": field " + name + " at offset " +
                                  std::to_string(f.offset) + " does not fit point_step " +
                                  std::to_string(cloud.point_step));
    }
    return f.offset;
  }
  throw std::invalid_argument(what + ": no field " + name);
}

}  // namespace

std::vector<Eigen::Vector3f> cloud_points(const sensor_msgs::PointCloud2& cloud,
                                          const std::string& what) {
  if (cloud.is_bigendian) {
    throw std::invalid_argument(what + ": a big-endian PointCloud2, which strata does not read");
  }
  const std::uint32_t ox = float32_offset(cloud, "x", what);
  const std::uint32_t oy = float32_offset(cloud, "y", what);
  const std::uint32_t oz = float32_offset(cloud, "z", what);
  const std::uint64_t row_bytes = std::uint64_t(cloud.width) * cloud.point_step;
  if (cloud.height > 0 && row_bytes > cloud.row_step) {
    throw std::invalid_argument(what + ": row_step " + std::to_string(cloud.row_step) +
                                " is less than width * point_step (" + std::to_string(row_bytes) +
                                ")");
  }
  const std::uint64_t needed = std::uint64_t(cloud.height) * cloud.row_step;
  if (cloud.data.size() < needed) {
    throw std::invalid_argument(what + ": " + std::to_string(cloud.data.size()) +
                                " bytes of data for height * row_step = " + std::to_string(needed));
  }
  std::vector<Eigen::Vector3f> points;
  points.reserve(std::size_t(cloud.width) * cloud.height);
  const auto at = [&](const std::uint8_t* p, std::uint32_t offset) {
    float v;
    std::memcpy(&v, p + offset, sizeof v);  // unaligned-safe; the host is little-endian
    return v;
  };
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    const std::uint8_t* r = cloud.data.data() + std::size_t(row) * cloud.row_step;
    for (std::uint32_t col = 0; col < cloud.width; ++col) {
      const std::uint8_t* p = r + std::size_t(col) * cloud.point_step;
      const Eigen::Vector3f v(at(p, ox), at(p, oy), at(p, oz));
      if (v.allFinite()) points.push_back(v);
    }
  }
  return points;
}

}  // namespace strata::ros
