#pragma once
// Internal: the coarse stage of registration, PCL's ICP or GICP on downsampled copies.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <strata/estimation/registration_params.hpp>
#include <vector>

namespace strata::estimation::detail {

struct CoarseAlignment {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  int iterations = 0;  ///< PCL iterations run (0 for CoarseMethod::none).
  bool pcl_converged = false;
};

/// Downsamples both clouds to params.voxel_size and aligns source to target from
/// `T_target_source_init` with params.method. Too few points after downsampling (fewer than
/// 10) or a PCL result that is not finite keep the initial guess: the refinement judges.
CoarseAlignment coarse_align(const std::vector<Eigen::Vector3f>& source,
                             const std::vector<Eigen::Vector3f>& target,
                             const Eigen::Isometry3d& T_target_source_init,
                             const CoarseParams& params);

}  // namespace strata::estimation::detail
