#pragma once
/// @file Point-cloud preprocessing before registration: non-finite and range filters, voxel
/// downsampling (DESIGN.md section 7). Clouds are plain arrays; PCL stays inside the .cpp.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace strata::estimation {

struct PreprocessParams {
  double min_range = 0.0;   ///< Points closer than this to the sensor origin are dropped [m].
  double max_range = 1e9;   ///< Points this far or farther are dropped [m].
  double voxel_size = 0.0;  ///< Side of the downsampling voxels [m]; 0 keeps every point.
  /// pcl::ApproximateVoxelGrid (a hash of voxels, faster, not exactly one point per voxel)
  /// instead of pcl::VoxelGrid (exact centroid per occupied voxel).
  bool approximate = false;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const PreprocessParams& params);

/// What preprocess() kept and why it dropped the rest.
struct FilteredCloud {
  std::vector<Eigen::Vector3f> points;
  std::size_t dropped_nonfinite = 0;  ///< NaN or Inf coordinates.
  std::size_t dropped_range = 0;      ///< Outside [min_range, max_range).
};

/// The finite points of `points`, in order.
std::vector<Eigen::Vector3f> remove_nonfinite(const std::vector<Eigen::Vector3f>& points);

/// The points whose distance to the origin (the sensor) lies in [min_range, max_range) [m].
/// Non-finite points are dropped as well.
std::vector<Eigen::Vector3f> range_filter(const std::vector<Eigen::Vector3f>& points,
                                          double min_range, double max_range);

/// One point per occupied voxel of side `voxel_size` [m], the centroid of its points (PCL
/// VoxelGrid), or with `approximate` PCL's ApproximateVoxelGrid. Where the cloud is too large for
/// VoxelGrid's 32-bit voxel indices at this size, ApproximateVoxelGrid is used instead.
/// Non-finite points are dropped. The output order is PCL's, not the input's.
/// @throws std::invalid_argument when voxel_size is not positive and finite.
std::vector<Eigen::Vector3f> voxel_downsample(const std::vector<Eigen::Vector3f>& points,
                                              double voxel_size, bool approximate = false);

/// remove_nonfinite, range_filter, then voxel_downsample when params.voxel_size > 0.
/// @throws std::invalid_argument when validate(params) reports a problem.
FilteredCloud preprocess(const std::vector<Eigen::Vector3f>& points,
                         const PreprocessParams& params);

}  // namespace strata::estimation
