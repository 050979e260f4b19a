#pragma once
/// @file Scan-to-scan registration: PCL ICP/GICP coarse alignment, then a Ceres refinement with
/// robust point-to-plane residuals against the target's local planes.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <strata/estimation/registration_params.hpp>
#include <strata/estimation/registration_result.hpp>
#include <vector>

namespace strata::estimation {

/// Registers `source` to `target`. Both clouds should be preprocessed (finite, in range, voxel
/// downsampled: the cost grows with their size); the coarse stage downsamples further by itself.
/// @param T_target_source_init Initial guess, mapping source points into the target frame.
/// @return The refined T_target_source with status; failed (never throws) for an empty cloud,
///         too few correspondences, a low inlier ratio, degenerate geometry (a single plane)
///         or no convergence.
/// @throws std::invalid_argument when validate(params) reports a problem.
/// Thread-safe: no shared state.
RegistrationResult register_scans(const std::vector<Eigen::Vector3f>& source,
                                  const std::vector<Eigen::Vector3f>& target,
                                  const Eigen::Isometry3d& T_target_source_init,
                                  const RegistrationParams& params = {});

}  // namespace strata::estimation
