#include <Eigen/LU>
#include <stdexcept>
#include <strata/estimation/se_sync_objective.hpp>

namespace strata::estimation {

SeSyncWeights se_sync_weights(const PoseGraphEdge& edge, int dimension) {
  const Eigen::Matrix<double, 6, 6>& I = edge.information;
  SeSyncWeights w;
  if (dimension == 2) {
    const Eigen::Matrix2d tt = I.topLeftCorner<2, 2>();
    w.tau = 2.0 / tt.inverse().trace();
    w.kappa = I(2, 2);
  } else {
    const Eigen::Matrix3d tt = I.topLeftCorner<3, 3>();
    const Eigen::Matrix3d rr = I.bottomRightCorner<3, 3>();
    w.tau = 3.0 / tt.inverse().trace();
    w.kappa = 3.0 / (2.0 * rr.inverse().trace());
  }
  return w;
}

double se_sync_edge_term(const PoseGraphEdge& edge, const SeSyncWeights& w,
                         const Eigen::Isometry3d& T_i, const Eigen::Isometry3d& T_j) {
  const Eigen::Matrix3d& R_i = T_i.linear();
  const Eigen::Matrix3d dR = T_j.linear() - R_i * edge.T_from_to.linear();
  const Eigen::Vector3d dt =
      T_j.translation() - T_i.translation() - R_i * edge.T_from_to.translation();
  return w.kappa * dR.squaredNorm() + w.tau * dt.squaredNorm();
}

double se_sync_objective(const PoseGraph& graph) {
  if (const std::string err = validate(graph); !err.empty()) {
    throw std::invalid_argument("se_sync_objective: " + err);
  }
  double F = 0.0;
  for (const PoseGraphEdge& e : graph.edges) {
    F += se_sync_edge_term(e, se_sync_weights(e, graph.dimension), graph.nodes[e.from].T_world_node,
                           graph.nodes[e.to].T_world_node);
  }
  return F;
}

}  // namespace strata::estimation
