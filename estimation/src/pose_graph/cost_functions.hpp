#pragma once
// Internal: Ceres cost functions and the angle manifold of the pose-graph solver.

#include <ceres/ceres.h>

#include <strata/estimation/pose_graph.hpp>
#include <strata/estimation/se_sync_objective.hpp>

namespace strata::estimation::detail {

/// Chordal (SE-Sync) cost of a 3D edge; blocks q_i (x, y, z, w), t_i, q_j, t_j. Analytic.
class ChordalCost3d final : public ceres::SizedCostFunction<12, 4, 3, 4, 3> {
 public:
  ChordalCost3d(const Eigen::Isometry3d& T_ij, const SeSyncWeights& w) : T_ij_(T_ij), w_(w) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Isometry3d T_ij_;
  SeSyncWeights w_;
};

/// Chordal cost of a 2D edge; blocks t_i (2), theta_i (1), t_j (2), theta_j (1). Analytic.
class ChordalCost2d final : public ceres::SizedCostFunction<6, 2, 1, 2, 1> {
 public:
  ChordalCost2d(const Eigen::Vector3d& z_ij, const SeSyncWeights& w) : z_ij_(z_ij), w_(w) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Vector3d z_ij_;
  SeSyncWeights w_;
};

/// Mahalanobis cost of a 3D edge (Ceres pose_graph_3d), automatic differentiation.
ceres::CostFunction* make_mahalanobis_cost_3d(const PoseGraphEdge& edge);

/// Mahalanobis cost of a 2D edge, automatic differentiation.
ceres::CostFunction* make_mahalanobis_cost_2d(const PoseGraphEdge& edge);

/// An angle on the circle: Plus wraps into [-pi, pi).
class AngleManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 1; }
  int TangentSize() const override { return 1; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace strata::estimation::detail
