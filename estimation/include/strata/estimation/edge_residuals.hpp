#pragma once
/// @file The residuals of one pose-graph edge under both cost models, with analytic Jacobians.
///
/// Tangent convention of the Jacobians: a 3D pose (R, t) moves as R <- Exp(w) R, t <- t + dt with
/// the tangent ordered (dt, w); a 2D pose (x, y, theta) moves additively.

#include <Eigen/Core>
#include <strata/estimation/pose_graph.hpp>
#include <strata/estimation/se_sync_objective.hpp>

namespace strata::estimation {

/// Chordal (SE-Sync) residual of a 3D edge: r = [sqrt(kappa) vec(R_j - R_i R_ij);
/// sqrt(tau) (t_j - t_i - R_i t_ij)], vec() column-major, so that ||r||^2 is the edge's term of F.
struct ChordalResidual3d {
  Eigen::Matrix<double, 12, 1> r;
  Eigen::Matrix<double, 12, 6> J_i;  ///< d r / d (dt_i, w_i).
  Eigen::Matrix<double, 12, 6> J_j;  ///< d r / d (dt_j, w_j).
};

/// Derivation: d/dw_k of Exp(w) R at w = 0 is [e_k]x R, so d vec(R_j)/dw_jk = vec([e_k]x R_j),
/// d vec(R_i R_ij)/dw_ik = vec([e_k]x R_i R_ij) and d (R_i t_ij)/dw_i = -[R_i t_ij]x.
ChordalResidual3d chordal_residual_3d(const Eigen::Isometry3d& T_ij, const SeSyncWeights& w,
                                      const Eigen::Isometry3d& T_i, const Eigen::Isometry3d& T_j);

/// Chordal residual of a 2D edge, with poses and measurement as (x, y, theta): r =
/// [sqrt(kappa) vec(R(th_j) - R(th_i) R(th_ij)); sqrt(tau) (t_j - t_i - R(th_i) t_ij)].
struct ChordalResidual2d {
  Eigen::Matrix<double, 6, 1> r;
  Eigen::Matrix<double, 6, 3> J_i;  ///< d r / d (x_i, y_i, theta_i).
  Eigen::Matrix<double, 6, 3> J_j;  ///< d r / d (x_j, y_j, theta_j).
};

/// Derivation: dR(theta)/dtheta = R(theta) S with S = [0 -1; 1 0].
ChordalResidual2d chordal_residual_2d(const Eigen::Vector3d& z_ij, const SeSyncWeights& w,
                                      const Eigen::Vector3d& x_i, const Eigen::Vector3d& x_j);

/// Unweighted error of the mahalanobis model in 3D, as in Ceres' pose_graph_3d example:
/// e = [R_i^T (t_j - t_i) - t_ij; 2 vec(q_ij * q_est^-1)] with q_est = q_i^-1 q_j, whose
/// rotational part is about the rotation vector of the discrepancy. Its cost is
/// 0.5 ||L^T e||^2 with information = L L^T.
Eigen::Matrix<double, 6, 1> mahalanobis_error_3d(const Eigen::Isometry3d& T_ij,
                                                 const Eigen::Isometry3d& T_i,
                                                 const Eigen::Isometry3d& T_j);

/// Unweighted error of the mahalanobis model in 2D: [R_i^T (t_j - t_i) - t_ij;
/// wrap(theta_j - theta_i - theta_ij)] with wrap() into [-pi, pi).
Eigen::Vector3d mahalanobis_error_2d(const Eigen::Vector3d& z_ij, const Eigen::Vector3d& x_i,
                                     const Eigen::Vector3d& x_j);

/// The edge's error in g2o's own convention, the one its information matrix belongs to:
/// 3D [t; vec(q)] of D = T_ij^-1 T_i^-1 T_j with q taken with w >= 0 (vec(q) is about half the
/// rotation vector), as g2o's EdgeSE3 computes it; 2D [t; theta] of the same D (EdgeSE2). Its
/// chi-square statistic is e^T Omega e with pose_dof() degrees of freedom.
Eigen::Matrix<double, 6, 1> g2o_error(const PoseGraph& graph, const PoseGraphEdge& edge);

/// e^T Omega e of g2o_error() at the graph's poses.
double edge_chi2(const PoseGraph& graph, const PoseGraphEdge& edge);

/// (x, y, theta) of a planar pose.
Eigen::Vector3d planar_vector(const Eigen::Isometry3d& T);

}  // namespace strata::estimation
