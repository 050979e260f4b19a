#include <Eigen/Cholesky>
#include <cmath>
#include <strata/estimation/pose_graph.hpp>

namespace strata::estimation {

const char* to_string(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::odometry:
      return "odometry";
    case EdgeKind::registration:
      return "registration";
    case EdgeKind::loop_closure:
      return "loop_closure";
  }
  return "unknown";
}

double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

Eigen::Isometry3d planar_pose(double x, double y, double theta) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

namespace {

bool is_spd(const Eigen::MatrixXd& m) {
  if (!m.allFinite()) return false;
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + m.cwiseAbs().maxCoeff())) {
    return false;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(m);
  return llt.info() == Eigen::Success;
}

}  // namespace

std::string validate(const PoseGraph& graph) {
  if (graph.dimension != 2 && graph.dimension != 3) {
    return "dimension must be 2 or 3, got " + std::to_string(graph.dimension);
  }
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    if (!graph.nodes[i].T_world_node.matrix().allFinite()) {
      return "node " + std::to_string(graph.nodes[i].id) + " has a non-finite pose";
    }
  }
  const int dof = pose_dof(graph);
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    const PoseGraphEdge& e = graph.edges[k];
    const std::string name = "edge " + std::to_string(k);
    if (e.from >= graph.nodes.size() || e.to >= graph.nodes.size()) {
      return name + " refers to a node index out of range";
    }
    if (e.from == e.to)
      return name + " connects node " + std::to_string(graph.nodes[e.from].id) + " to itself";
    if (!e.T_from_to.matrix().allFinite()) return name + " has a non-finite measurement";
    if (!is_spd(e.information.topLeftCorner(dof, dof))) {
      return name + " has an information matrix that is not symmetric positive definite";
    }
  }
  return {};
}

}  // namespace strata::estimation
