#pragma once
// Internal: pose-graph edges of the mapping pipeline and the information matrices they carry.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <strata/estimation/pipeline_params.hpp>
#include <strata/estimation/pose_graph.hpp>

namespace strata::estimation::detail {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Information in g2o's order (x, y, z, qx, qy, qz; the quaternion's vector part is half the
/// rotation vector) from a covariance over (translation, rotation vector).
Matrix6d g2o_information(const Matrix6d& cov_translation_rotation);

/// The covariance over (translation, rotation vector) of a right perturbation of M = A X B,
/// given that of a left perturbation of X ordered (rotation vector, translation), which is what
/// RegistrationResult::covariance holds: delta_R = Ad(M^-1 A) delta_L.
Matrix6d right_covariance_of_product(const Matrix6d& cov_left_rotation_first,
                                     const Eigen::Isometry3d& A, const Eigen::Isometry3d& M);

/// The odometry edge between scans `from` and `to`: the relative odometry pose, with standard
/// deviations from `noise` growing with the distance driven and the angle turned.
PoseGraphEdge odometry_edge(std::size_t from, std::size_t to, const Eigen::Isometry3d& T_odom_from,
                            const Eigen::Isometry3d& T_odom_to, const OdometryEdgeNoise& noise);

/// An edge measured by registration: T_from_to with the registration's covariance propagated
/// (right_covariance_of_product) plus isotropic floors.
PoseGraphEdge measured_edge(std::size_t from, std::size_t to, EdgeKind kind,
                            const Eigen::Isometry3d& T_from_to,
                            const Matrix6d& cov_translation_rotation, double sigma_translation,
                            double sigma_rotation);

}  // namespace strata::estimation::detail
