#include "ceres_graph.hpp"

#include <strata/estimation/edge_residuals.hpp>
#include <strata/estimation/graph_components.hpp>
#include <strata/estimation/se_sync_objective.hpp>

#include "cost_functions.hpp"

namespace strata::estimation::detail {
namespace {

ceres::Problem::Options problem_options() {
  ceres::Problem::Options o;
  // The problem owns cost functions, loss and manifolds (shared ones are deleted once).
  o.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  o.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  o.manifold_ownership = ceres::TAKE_OWNERSHIP;
  // Residual blocks are never removed, so skip the bookkeeping that fast removal needs.
  o.enable_fast_removal = false;
  return o;
}

ceres::LossFunction* make_loss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::huber:
      return new ceres::HuberLoss(scale);
    case RobustLoss::cauchy:
      return new ceres::CauchyLoss(scale);
    case RobustLoss::none:
      break;
  }
  return nullptr;
}

}  // namespace

CeresGraph::CeresGraph(const PoseGraph& graph, CostModel cost, RobustLoss loss, double loss_scale)
    : dimension_(graph.dimension),
      stride_(graph.dimension == 3 ? 7 : 3),
      values_(stride_ * graph.nodes.size(), 0.0),
      fixed_(graph.nodes.size(), false),
      problem_(problem_options()) {
  std::vector<Eigen::Isometry3d> poses;
  for (const PoseGraphNode& n : graph.nodes) poses.push_back(n.T_world_node);
  set_poses(poses);
  ceres::LossFunction* loop_loss = make_loss(loss, loss_scale);
  const bool is3d = dimension_ == 3;
  bool loss_used = false;
  for (const PoseGraphEdge& e : graph.edges) {
    ceres::CostFunction* f = nullptr;
    loss_used = loss_used || e.kind == EdgeKind::loop_closure;
    if (cost == CostModel::chordal) {
      const SeSyncWeights w = se_sync_weights(e, dimension_);
      f = is3d ? static_cast<ceres::CostFunction*>(new ChordalCost3d(e.T_from_to, w))
               : new ChordalCost2d(planar_vector(e.T_from_to), w);
    } else {
      f = is3d ? make_mahalanobis_cost_3d(e) : make_mahalanobis_cost_2d(e);
    }
    ceres::LossFunction* l = e.kind == EdgeKind::loop_closure ? loop_loss : nullptr;
    if (is3d) {  // blocks as the cost functions declare them: 3D (q, t), 2D (t, theta)
      problem_.AddResidualBlock(f, l, rotation(e.from), translation(e.from), rotation(e.to),
                                translation(e.to));
    } else {
      problem_.AddResidualBlock(f, l, translation(e.from), rotation(e.from), translation(e.to),
                                rotation(e.to));
    }
  }
  if (!loss_used) delete loop_loss;  // the problem owns it only once a block uses it
  // Blocks of isolated nodes were never added: add them so that every node has its blocks.
  ceres::Manifold* quaternion =
      is3d ? static_cast<ceres::Manifold*>(new ceres::EigenQuaternionManifold) : new AngleManifold;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    problem_.AddParameterBlock(rotation(i), is3d ? 4 : 1, quaternion);
    problem_.AddParameterBlock(translation(i), is3d ? 3 : 2);
  }
  // The gauge: the first node of each component stays where it is.
  for (std::size_t root : connected_components(graph).root_of) {
    fixed_[root] = true;
    problem_.SetParameterBlockConstant(rotation(root));
    problem_.SetParameterBlockConstant(translation(root));
  }
}

void CeresGraph::set_poses(const std::vector<Eigen::Isometry3d>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d t = poses[i].translation();
    if (dimension_ == 3) {
      const Eigen::Quaterniond q(poses[i].linear());
      std::copy(q.coeffs().data(), q.coeffs().data() + 4, rotation(i));
      std::copy(t.data(), t.data() + 3, translation(i));
    } else {
      *rotation(i) = yaw_of(poses[i]);
      std::copy(t.data(), t.data() + 2, translation(i));
    }
  }
}

void CeresGraph::get_poses(PoseGraph& graph) const {
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const double* v = &values_[stride_ * i];
    Eigen::Isometry3d& T = graph.nodes[i].T_world_node;
    if (dimension_ == 3) {
      T.linear() = Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized().toRotationMatrix();
      T.translation() = Eigen::Vector3d(v[4], v[5], v[6]);
    } else {
      T = planar_pose(v[0], v[1], v[2]);
    }
  }
}

double CeresGraph::cost() {
  double c = 0.0;
  ceres::Problem::EvaluateOptions o;
  problem_.Evaluate(o, &c, nullptr, nullptr, nullptr);
  return c;
}

}  // namespace strata::estimation::detail
