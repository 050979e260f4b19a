#pragma once
/// @file Marginal position uncertainty of the nodes of a pose graph.

#include <cstddef>
#include <strata/estimation/pose_graph.hpp>
#include <string>
#include <vector>

namespace strata::estimation {

struct PositionUncertaintyParams {
  /// Nodes evaluated at most, evenly spaced along the node order (the trajectory); each costs
  /// three back-substitutions with the factorised Hessian [1].
  int max_nodes = 100;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const PositionUncertaintyParams& params);

struct NodeUncertainty {
  std::size_t node = 0;         ///< Index into PoseGraph::nodes.
  double sigma_position = 0.0;  ///< sqrt(trace(Sigma_tt)) of the node's position [m].
};

/// The marginal covariance Sigma_tt of each sampled node's position under the mahalanobis model
/// at the graph's poses: the inverse Gauss-Newton Hessian (J^T J)^-1 of the whitened residuals
/// (ceres::Covariance, sparse QR), relative to the fixed first node of the node's component
/// (whose sigma is 0). It is the first-order (Laplace) approximation around the current poses,
/// so it is meaningful at an optimum of the mahalanobis cost; elsewhere it is only indicative.
/// @return the sampled nodes in node order; empty if the covariance is rank deficient.
/// @throws std::invalid_argument if validate(graph) or validate(params) fails.
std::vector<NodeUncertainty> position_uncertainty(const PoseGraph& graph,
                                                  const PositionUncertaintyParams& params = {});

}  // namespace strata::estimation
