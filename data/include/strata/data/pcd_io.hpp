#pragma once
/// @file PCD (Point Cloud Library) files: read x, y, z of any PCD v0.6/v0.7 file, write x y z.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace strata::data {

/// The x, y, z fields of a PCD file. Other fields are skipped. NaN points (organised clouds use
/// them for no-return) are kept: filtering is the caller's choice.
struct PcdCloud {
  std::vector<Eigen::Vector3f> points;
  std::size_t width = 0;
  std::size_t height = 1;
  /// The VIEWPOINT line (sensor pose the points are relative to); identity when absent.
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();
};

enum class PcdEncoding { ascii, binary };

/// Reads DATA ascii, binary and binary_compressed files with F4 or F8 x/y/z fields.
/// @throws ParseError naming the file and the header line or byte offset that is wrong.
PcdCloud read_pcd(const std::string& path);

/// Writes x y z as F4, atomically. `viewpoint` goes into the VIEWPOINT line.
void write_pcd(const std::string& path, const std::vector<Eigen::Vector3f>& points,
               PcdEncoding encoding = PcdEncoding::binary,
               const Eigen::Isometry3d& viewpoint = Eigen::Isometry3d::Identity());

}  // namespace strata::data
