#pragma once
// Internal: the Ceres refinement shared by scan-to-scan and scan-to-map registration. The
// caller supplies the association (which plane each source point is measured against); this
// alternates association and a robust Ceres solve until the pose stops moving, then judges the
// geometry and computes the covariance.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <strata/estimation/registration_params.hpp>
#include <strata/estimation/registration_result.hpp>
#include <vector>

namespace strata::estimation::detail {

/// Source point `source` (index into the source cloud) is measured against the plane (q, n).
struct Correspondence {
  int source = 0;
  Eigen::Vector3d q = Eigen::Vector3d::Zero();   ///< Target frame [m].
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  ///< Unit normal; zero: fitness only, no residual.
  double distance = 0.0;  ///< Distance to the target for fitness and inliers [m].
  bool counted = true;    ///< Counts for fitness and inliers (once per source point).
};

/// Fills the correspondences of the source points under `T_target_source` (source points
/// already transformed: points_target[i] = T_target_source * source[i]).
using Associate = std::function<void(const std::vector<Eigen::Vector3d>& points_target,
                                     std::vector<Correspondence>& out)>;

/// Refines `T_init` and fills every field of the result except coarse_iterations. With
/// `finish`, once the rounds have converged more rounds follow with that association until they
/// converge again (a stricter one, which would not find the basin from afar); the verdict is
/// taken with `associate` all the same. With `T_guess` (the registration's own initial guess,
/// before any coarse stage), directions the result's association supports by less than
/// params.min_direction_support are held there (RefineParams::min_direction_support).
RegistrationResult refine_pose(const std::vector<Eigen::Vector3f>& source,
                               const Eigen::Isometry3d& T_init, const Associate& associate,
                               const RefineParams& params, const Associate* finish = nullptr,
                               const Eigen::Isometry3d* T_guess = nullptr);

/// A failed result with `failure`, `reason` and the initial guess.
RegistrationResult failed_result(const Eigen::Isometry3d& T_init, RegistrationFailure failure,
                                 const std::string& reason);

}  // namespace strata::estimation::detail
