#pragma once
/// @file The SE-Sync objective F, so that results compare with the published optima.

#include <strata/estimation/pose_graph.hpp>
#include <vector>

namespace strata::estimation {

/// Isotropic weights of one edge in SE-Sync's Problem 1.
struct SeSyncWeights {
  double kappa = 0.0;  ///< Rotation weight; multiplies a squared Frobenius norm [1].
  double tau = 0.0;    ///< Translation weight [1/m^2].
};

/// The weights from the edge's information, as SE-Sync's SESync_utils.cpp extracts them:
/// 3D: tau = 3 / trace(Omega_tt^-1), kappa = 3 / (2 trace(Omega_rr^-1)) with Omega_tt the
/// upper-left and Omega_rr the lower-right 3x3 block; 2D: tau = 2 / trace(Omega_tt^-1) with the
/// 2x2 block, kappa = Omega(2, 2). Off-diagonal blocks are ignored.
SeSyncWeights se_sync_weights(const PoseGraphEdge& edge, int dimension);

/// One edge's term of F at poses T_i, T_j (Rosen et al., IJRR 2019, Problem 1):
/// kappa ||R_j - R_i R_ij||_F^2 + tau ||t_j - t_i - R_i t_ij||^2.
double se_sync_edge_term(const PoseGraphEdge& edge, const SeSyncWeights& w,
                         const Eigen::Isometry3d& T_i, const Eigen::Isometry3d& T_j);

/// F = sum of se_sync_edge_term over all edges at the graph's node poses (no factor 1/2). In 2D
/// the rotations are 3x3 about z, whose Frobenius distance equals that of the 2x2 blocks.
/// A Ceres problem with residuals sqrt(kappa) vec(...) and sqrt(tau) (...) has cost F / 2.
/// @throws std::invalid_argument if validate(graph) fails.
double se_sync_objective(const PoseGraph& graph);

}  // namespace strata::estimation
