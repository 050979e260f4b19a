#include <cmath>
#include <cstdint>
#include <cstring>
#include <strata/data/atomic_file.hpp>
#include <strata/data/kitti_reader.hpp>
#include <strata/data/parse_error.hpp>

namespace strata::data {
namespace {

float float_at(const std::string& bytes, std::size_t offset) {
  float v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);  // the files and our targets are little-endian
  return v;
}

// KITTI intensities are reflectances in [0, 1]; a coordinate column rarely stays inside it.
bool looks_like_xyzi(const std::string& bytes) {
  for (std::size_t off = 12; off + 4 <= bytes.size(); off += 16) {
    const float i = float_at(bytes, off);
    if (!(i >= 0.0f && i <= 1.0f)) return false;
  }
  return true;
}

}  // namespace

std::vector<Eigen::Vector3f> read_kitti_bin(const std::string& path, KittiLayout layout) {
  const std::string bytes = read_file(path);
  const std::size_t size = bytes.size();
  if (layout == KittiLayout::automatic) {
    const bool by16 = size % 16 == 0, by12 = size % 12 == 0;
    if (!by16 && !by12) {
      throw ParseError::at_offset(path, size - size % 12,
                                  "size " + std::to_string(size) +
                                      " bytes is a multiple of neither 12 (x y z) nor 16 "
                                      "(x y z intensity) bytes per point: truncated point");
    }
    layout = by16 && (!by12 || looks_like_xyzi(bytes)) ? KittiLayout::xyzi : KittiLayout::xyz;
  }
  const std::size_t stride = layout == KittiLayout::xyzi ? 16 : 12;
  if (size % stride != 0) {
    throw ParseError::at_offset(path, size - size % stride,
                                "size " + std::to_string(size) + " bytes is not a multiple of " +
                                    std::to_string(stride) + " bytes per point: truncated point");
  }
  std::vector<Eigen::Vector3f> points(size / stride);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t off = i * stride;
    const Eigen::Vector3f p(float_at(bytes, off), float_at(bytes, off + 4),
                            float_at(bytes, off + 8));
    if (!p.allFinite()) {
      throw ParseError::at_offset(path, off, "non-finite coordinate in point " + std::to_string(i));
    }
    points[i] = p;
  }
  return points;
}

}  // namespace strata::data
