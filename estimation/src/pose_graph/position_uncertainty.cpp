#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/estimation/position_uncertainty.hpp>
#include <utility>

#include "ceres_graph.hpp"

namespace strata::estimation {

std::string validate(const PositionUncertaintyParams& params) {
  if (params.max_nodes < 1)
    return "max_nodes must be >= 1, got " + std::to_string(params.max_nodes);
  return {};
}

std::vector<NodeUncertainty> position_uncertainty(const PoseGraph& graph,
                                                  const PositionUncertaintyParams& params) {
  if (std::string err = validate(graph); !err.empty()) {
    throw std::invalid_argument("position_uncertainty: " + err);
  }
  if (std::string err = validate(params); !err.empty()) {
    throw std::invalid_argument("position_uncertainty: " + err);
  }
  std::vector<NodeUncertainty> out;
  const std::size_t n = graph.nodes.size();
  if (n == 0) return out;
  detail::CeresGraph cg(graph, CostModel::mahalanobis, RobustLoss::none, 1.0);
  const std::size_t samples = std::min<std::size_t>(n, static_cast<std::size_t>(params.max_nodes));
  std::vector<std::size_t> nodes;
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t i = samples == 1 ? 0 : k * (n - 1) / (samples - 1);
    if (nodes.empty() || nodes.back() != i) nodes.push_back(i);
  }
  std::vector<std::pair<const double*, const double*>> blocks;
  for (std::size_t i : nodes) {
    if (!cg.fixed()[i]) blocks.emplace_back(cg.translation(i), cg.translation(i));
  }
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  ceres::Covariance covariance(options);
  if (!blocks.empty() && !covariance.Compute(blocks, &cg.problem())) return out;
  const int d = graph.dimension;
  for (std::size_t i : nodes) {
    NodeUncertainty u;
    u.node = i;
    if (!cg.fixed()[i]) {
      double S[9] = {};  // d x d, row-major
      covariance.GetCovarianceBlock(cg.translation(i), cg.translation(i), S);
      double trace = 0.0;
      for (int k = 0; k < d; ++k) trace += S[k * d + k];
      u.sigma_position = std::sqrt(std::max(0.0, trace));
    }
    out.push_back(u);
  }
  return out;
}

}  // namespace strata::estimation
