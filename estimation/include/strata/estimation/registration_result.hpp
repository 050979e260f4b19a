#pragma once
/// @file What a registration returns: the pose, its uncertainty and a verdict.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>

namespace strata::estimation {

enum class RegistrationStatus {
  converged,  ///< The refinement converged on geometry that constrains all six DoF.
  failed,     ///< See `reason`; `T_target_source` must not be used.
};

/// Why a registration failed; `none` when it converged.
enum class RegistrationFailure {
  none,
  invalid_input,  ///< Empty source or target, or non-finite initial guess.
  too_few_correspondences,
  low_inlier_ratio,
  degenerate,      ///< The geometry leaves a direction unconstrained (a plane, a corridor).
  not_converged,   ///< Still moving after the last refinement round.
  solver_failure,  ///< Ceres reported a numerical failure.
};

struct RegistrationResult {
  /// Maps source points into the target (scan or map) frame. When failed, the last estimate
  /// (or the initial guess for invalid input), for diagnosis only.
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  /// Covariance of a left perturbation (rotation vector [rad], translation [m]) of
  /// T_target_source, both in the target frame: T = Exp(delta) T_est. From ceres::Covariance,
  /// scaled by the residual variance (final cost per degree of freedom).
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  RegistrationStatus status = RegistrationStatus::failed;
  RegistrationFailure failure = RegistrationFailure::invalid_input;
  std::string reason;         ///< One line; empty when converged.
  int coarse_iterations = 0;  ///< PCL iterations of the coarse stage.
  int iterations = 0;         ///< Refinement rounds (association + Ceres solve).
  int solver_iterations = 0;  ///< Ceres iterations over all rounds.
  double final_cost = 0.0;    ///< Ceres cost (0.5 sum of robustified squares) [m^2].
  double fitness = 0.0;       ///< Mean squared distance of the correspondences [m^2] (as PCL's).
  double inlier_ratio = 0.0;  ///< Source points within inlier_distance of the target.
  std::size_t correspondences = 0;  ///< Residuals of the last round.
  double conditioning = 0.0;        ///< Smallest / largest eigenvalue of the scaled Hessian.
  /// Directions held at the initial guess for lack of support (refine.min_direction_support).
  int held_directions = 0;

  bool ok() const { return status == RegistrationStatus::converged; }
};

/// "converged", "failed".
const char* to_string(RegistrationStatus status);
/// "none", "invalid_input", "too_few_correspondences", ...
const char* to_string(RegistrationFailure failure);

}  // namespace strata::estimation
