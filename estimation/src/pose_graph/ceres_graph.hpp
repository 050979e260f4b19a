#pragma once
// Internal: a pose graph as a Ceres problem, shared by the solver and the covariance.

#include <ceres/ceres.h>

#include <strata/estimation/pose_graph.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <vector>

namespace strata::estimation::detail {

/// Parameter blocks per node: 3D [qx qy qz qw | tx ty tz], 2D [x y | theta]. The first node of
/// every component is constant.
class CeresGraph {
 public:
  CeresGraph(const PoseGraph& graph, CostModel cost, RobustLoss loss, double loss_scale);

  ceres::Problem& problem() { return problem_; }
  double* rotation(std::size_t node) {
    return &values_[stride_ * node + (dimension_ == 3 ? 0 : 2)];
  }
  double* translation(std::size_t node) {
    return &values_[stride_ * node + (dimension_ == 3 ? 4 : 0)];
  }
  const std::vector<bool>& fixed() const { return fixed_; }

  /// Sets the parameter blocks from poses / copies them back into the graph's nodes.
  void set_poses(const std::vector<Eigen::Isometry3d>& poses);
  void get_poses(PoseGraph& graph) const;
  /// 0.5 sum rho(||r||^2) at the current values.
  double cost();

 private:
  int dimension_;
  std::size_t stride_;
  std::vector<double> values_;
  std::vector<bool> fixed_;
  ceres::Problem problem_;
};

}  // namespace strata::estimation::detail
