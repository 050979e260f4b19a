#pragma once
/// @file Reader for KITTI Velodyne scans (.bin): little-endian float32 points, either x y z
/// intensity (16 bytes, the KITTI layout) or x y z (12 bytes, as gtsam_points ships them).

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace strata::data {

/// Bytes per point of a KITTI .bin file.
enum class KittiLayout {
  automatic,  ///< 16 when the size is a multiple of 16 only, 12 when of 12 only; else an error.
  xyz,        ///< 12 bytes.
  xyzi,       ///< 16 bytes; the intensity is skipped.
};

/// Reads the points of a KITTI .bin file (metres, Velodyne frame: x forward, y left, z up).
/// With `automatic`, a size that is a multiple of both 12 and 16 (48 bytes and multiples) is
/// ambiguous and read as 16-byte points when every fourth float is an intensity in [0, 1], else
/// as 12-byte points.
/// @throws ParseError naming the file and the byte offset: a size that fits neither layout
///         (or not the one asked for), or a non-finite coordinate.
std::vector<Eigen::Vector3f> read_kitti_bin(const std::string& path,
                                            KittiLayout layout = KittiLayout::automatic);

}  // namespace strata::data
