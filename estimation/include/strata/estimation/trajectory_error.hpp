#pragma once
/// @file Absolute and relative pose error of an estimated trajectory against a reference.

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace strata::estimation {

/// Summary of a set of error values [m].
struct ErrorStats {
  std::size_t count = 0;
  double rmse = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double max = 0.0;
};

/// RMSE, mean, median (mean of the two middle values for an even count) and max; all zero when
/// `values` is empty.
ErrorStats error_stats(std::vector<double> values);

/// The rigid transform T (no scale) minimising sum ||T source_i - target_i||^2 (Umeyama, "Least-
/// squares estimation of transformation parameters between two point patterns", IEEE TPAMI
/// 13(4), 1991, eqs. 40-42: SVD of the cross-covariance with the reflection fixed).
/// @throws std::invalid_argument if the sizes differ or fewer than 3 points are given.
Eigen::Isometry3d umeyama_alignment(const std::vector<Eigen::Vector3d>& source,
                                    const std::vector<Eigen::Vector3d>& target);

struct TrajectoryErrorParams {
  /// Align the estimate to the reference with umeyama_alignment() of the positions before the
  /// APE (evo's --align); the RPE does not depend on it.
  bool align_se3 = false;
};

/// Translation errors as evo computes them by default (Grupp, evo, 2017): APE_i =
/// ||t(P_ref_i^-1 T P_est_i)||, RPE_i = ||t((Q_i^-1 Q_i+1)^-1 (P_i^-1 P_i+1))|| over consecutive
/// poses (delta = 1 pose), Q the reference and P the estimate.
struct TrajectoryError {
  ErrorStats ape;                                                          ///< [m]
  ErrorStats rpe;                                                          ///< [m]
  std::vector<double> ape_per_pose;                                        ///< [m], one per pose.
  Eigen::Isometry3d T_reference_estimate = Eigen::Isometry3d::Identity();  ///< Alignment used.
};

/// Pose i of `estimate` is compared with pose i of `reference`.
/// @throws std::invalid_argument if the sizes differ or are zero, or if alignment is asked for
/// fewer than 3 poses.
TrajectoryError trajectory_error(const std::vector<Eigen::Isometry3d>& estimate,
                                 const std::vector<Eigen::Isometry3d>& reference,
                                 const TrajectoryErrorParams& params = {});

}  // namespace strata::estimation
