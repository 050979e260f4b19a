#pragma once
// Internal: the one residual of the refinement, a signed distance to a plane.

#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <utility>
#include <vector>

namespace strata::estimation::detail {

// Derivation. A refinement round starts from the pose T0 = T_target_source and moves the source
// points p0 = T0 p_source by a left perturbation delta = (omega, tau) in the target frame:
//
//     p'(delta) = Exp(omega) p0 + tau,         T_target_source <- Exp(omega) T0, translated by tau.
//
// Against a plane through q with unit normal n the residual is the signed distance
//
//     r(delta) = n^T (p'(delta) - q),          dr/dtau = n^T,  dr/domega|_0 = (p0 x n)^T.
//
// Its three uses differ only in q and n:
// - scan to scan: q is the nearest target point and n the normal of the plane fitted to its
//   neighbours (point-to-plane ICP, Chen and Medioni 1992);
// - scan to MLS map, horizontal patch of height mu in the cell of p': n = e_z, q = (., ., mu), so
//   r = p'_z - mu, the height residual;
// - scan to MLS map, vertical patch: n = (n_x, n_y, 0), the wall normal fitted to the cell centres
//   of the neighbouring vertical patches, q on that wall line, so r = n_xy^T (p'_xy - q_xy), the
//   horizontal point-to-plane residual (a wall says nothing about height).
// Omega is a rotation vector. The Jacobian is analytic (automatic differentiation of the same
// expression cost a tenth of the refinement): with p' = Exp(omega) p0,
//
//     d(Exp(omega) p0)/domega = -[p']_x J_l(omega),   so   dr/domega = (p' x n)^T J_l(omega),
//
// J_l(omega) = I + (1 - cos t) / t^2 [omega]_x + (t - sin t) / t^3 [omega]_x^2 (t = |omega|) being
// the left Jacobian of SO(3), I at omega = 0 (Barfoot, State Estimation for Robotics, 7.1.5).
// The robust loss (Huber or Cauchy) wraps r.
/// R = Exp(omega) and, when wanted, the left Jacobian J_l(omega) of SO(3) (formula above).
inline void exp_and_left_jacobian(const Eigen::Vector3d& omega, Eigen::Matrix3d& R,
                                  Eigen::Matrix3d* J_l) {
  const double t = omega.norm();
  R = t > 0.0 ? Eigen::AngleAxisd(t, omega / t).toRotationMatrix() : Eigen::Matrix3d::Identity();
  if (!J_l) return;
  J_l->setIdentity();
  if (t > 1e-8) {
    Eigen::Matrix3d W;
    W << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
    *J_l += (1.0 - std::cos(t)) / (t * t) * W + (t - std::sin(t)) / (t * t * t) * W * W;
  }
}

class PlaneResidual final : public ceres::SizedCostFunction<1, 6> {
 public:
  /// p0: the source point under the round's starting pose (target frame); q, n: a point of the
  /// plane and its unit normal [m].
  PlaneResidual(const Eigen::Vector3d& p0, const Eigen::Vector3d& q, const Eigen::Vector3d& n)
      : p0_(p0), q_(q), n_(n) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> omega(parameters[0]);
    const Eigen::Map<const Eigen::Vector3d> tau(parameters[0] + 3);
    const bool jac = jacobians != nullptr && jacobians[0] != nullptr;
    Eigen::Matrix3d R, J_l;
    exp_and_left_jacobian(omega, R, jac ? &J_l : nullptr);
    const Eigen::Vector3d p = R * p0_;
    residuals[0] = n_.dot(p + tau - q_);
    if (!jac) return true;
    const Eigen::RowVector3d d_omega = p.cross(n_).transpose() * J_l;
    for (int k = 0; k < 3; ++k) {
      jacobians[0][k] = d_omega[k];
      jacobians[0][3 + k] = n_[k];
    }
    return true;
  }

 private:
  Eigen::Vector3d p0_, q_, n_;
};

// The same residuals for a whole batch of correspondences in one block, for the rounds: the
// rotation and J_l are built once per evaluation instead of once per point, and Ceres handles a
// few hundred blocks instead of tens of thousands. The robust loss enters as iteratively
// reweighted least squares: each residual is scaled by sqrt(rho'(r0^2)) at the round's start
// (delta = 0), which gives the robust cost's gradient there and its Gauss-Newton Hessian.
class PlaneResidualBatch final : public ceres::CostFunction {
 public:
  struct Item {
    Eigen::Vector3d p0, q, n;
    double weight;  // sqrt of the loss derivative at the round's start
  };

  explicit PlaneResidualBatch(std::vector<Item> items) : items_(std::move(items)) {
    set_num_residuals(static_cast<int>(items_.size()));
    mutable_parameter_block_sizes()->push_back(6);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> omega(parameters[0]);
    const Eigen::Map<const Eigen::Vector3d> tau(parameters[0] + 3);
    const bool jac = jacobians != nullptr && jacobians[0] != nullptr;
    Eigen::Matrix3d R, J_l;
    exp_and_left_jacobian(omega, R, jac ? &J_l : nullptr);
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const Item& it = items_[i];
      const Eigen::Vector3d p = R * it.p0;
      residuals[i] = it.weight * it.n.dot(p + tau - it.q);
      if (!jac) continue;
      const Eigen::RowVector3d d_omega = it.weight * p.cross(it.n).transpose() * J_l;
      double* row = jacobians[0] + 6 * i;  // row-major, one row per residual
      for (int k = 0; k < 3; ++k) {
        row[k] = d_omega[k];
        row[3 + k] = it.weight * it.n[k];
      }
    }
    return true;
  }

 private:
  std::vector<Item> items_;
};

}  // namespace strata::estimation::detail
