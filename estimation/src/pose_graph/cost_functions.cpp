#include "cost_functions.hpp"

#include <Eigen/Cholesky>
#include <strata/estimation/edge_residuals.hpp>

#include "residual_functors.hpp"

namespace strata::estimation::detail {
namespace {

// Writes a fixed-size value into Ceres' raw output array.
template <typename M, typename Expr>
void assign(double* out, const Expr& value) {
  Eigen::Map<M> m(out);
  m = value;
}

// d w / d q for q = (x, y, z, w) in Eigen's coefficient order, where w is the rotation vector of
// a left perturbation: Exp(w) R(q) = R(q + dq) to first order, i.e. [w/2; 0] (x) q = dq, so
// w = 2 vec(dq (x) q^*) = 2 (q_w dq_v - dq_w q_v + q_v x dq_v). Multiplying the tangent Jacobian
// by this 3x4 matrix gives the ambient Jacobian that Ceres expects; EigenQuaternionManifold's
// PlusJacobian P then satisfies (dw/dq) P = 2 I, the factor of its half-angle tangent.
Eigen::Matrix<double, 3, 4> rotation_vector_by_quaternion(const double* q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  Eigen::Matrix<double, 3, 4> M;
  M << w, -z, y, -x,  //
      z, w, -x, -y,   //
      -y, x, w, -z;
  return 2.0 * M;
}

Eigen::Isometry3d pose_of(const double* q, const double* t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
  T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return T;
}

template <int N, int DOF>
Eigen::Matrix<double, DOF, DOF> sqrt_information(const PoseGraphEdge& edge) {
  // information = L L^T, so e^T information e = ||L^T e||^2.
  const Eigen::Matrix<double, DOF, DOF> info = edge.information.topLeftCorner<DOF, DOF>();
  return info.llt().matrixL().transpose();
}

struct Mahalanobis3d {
  template <typename T>
  bool operator()(const T* q_a, const T* p_a, const T* q_b, const T* p_b, T* residuals) const {
    Eigen::Matrix<T, 6, 1> e;
    mahalanobis_error_3d(q_ab, p_ab, q_a, p_a, q_b, p_b, e.data());
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residuals);
    r = sqrt_info.template cast<T>() * e;
    return true;
  }
  Eigen::Quaterniond q_ab;
  Eigen::Vector3d p_ab;
  Eigen::Matrix<double, 6, 6> sqrt_info;
};

struct Mahalanobis2d {
  template <typename T>
  bool operator()(const T* p_a, const T* th_a, const T* p_b, const T* th_b, T* residuals) const {
    Eigen::Matrix<T, 3, 1> e;
    mahalanobis_error_2d(z, p_a, th_a, p_b, th_b, e.data());
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residuals);
    r = sqrt_info.template cast<T>() * e;
    return true;
  }
  Eigen::Vector3d z;
  Eigen::Matrix3d sqrt_info;
};

}  // namespace

bool ChordalCost3d::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const ChordalResidual3d c = chordal_residual_3d(T_ij_, w_, pose_of(parameters[0], parameters[1]),
                                                  pose_of(parameters[2], parameters[3]));
  assign<Eigen::Matrix<double, 12, 1>>(residuals, c.r);
  if (jacobians == nullptr) return true;
  using Jq = Eigen::Matrix<double, 12, 4, Eigen::RowMajor>;
  using Jt = Eigen::Matrix<double, 12, 3, Eigen::RowMajor>;
  if (jacobians[0])
    assign<Jq>(jacobians[0], c.J_i.rightCols<3>() * rotation_vector_by_quaternion(parameters[0]));
  if (jacobians[1]) assign<Jt>(jacobians[1], c.J_i.leftCols<3>());
  if (jacobians[2])
    assign<Jq>(jacobians[2], c.J_j.rightCols<3>() * rotation_vector_by_quaternion(parameters[2]));
  if (jacobians[3]) assign<Jt>(jacobians[3], c.J_j.leftCols<3>());
  return true;
}

bool ChordalCost2d::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const Eigen::Vector3d x_i(parameters[0][0], parameters[0][1], parameters[1][0]);
  const Eigen::Vector3d x_j(parameters[2][0], parameters[2][1], parameters[3][0]);
  const ChordalResidual2d c = chordal_residual_2d(z_ij_, w_, x_i, x_j);
  assign<Eigen::Matrix<double, 6, 1>>(residuals, c.r);
  if (jacobians == nullptr) return true;
  using Jt = Eigen::Matrix<double, 6, 2, Eigen::RowMajor>;
  if (jacobians[0]) assign<Jt>(jacobians[0], c.J_i.leftCols<2>());
  if (jacobians[1]) assign<Eigen::Matrix<double, 6, 1>>(jacobians[1], c.J_i.col(2));
  if (jacobians[2]) assign<Jt>(jacobians[2], c.J_j.leftCols<2>());
  if (jacobians[3]) assign<Eigen::Matrix<double, 6, 1>>(jacobians[3], c.J_j.col(2));
  return true;
}

ceres::CostFunction* make_mahalanobis_cost_3d(const PoseGraphEdge& edge) {
  auto* f = new Mahalanobis3d{Eigen::Quaterniond(edge.T_from_to.linear()),
                              edge.T_from_to.translation(), sqrt_information<6, 6>(edge)};
  return new ceres::AutoDiffCostFunction<Mahalanobis3d, 6, 4, 3, 4, 3>(f);
}

ceres::CostFunction* make_mahalanobis_cost_2d(const PoseGraphEdge& edge) {
  auto* f = new Mahalanobis2d{planar_vector(edge.T_from_to), sqrt_information<3, 3>(edge)};
  return new ceres::AutoDiffCostFunction<Mahalanobis2d, 3, 2, 1, 2, 1>(f);
}

bool AngleManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  *x_plus_delta = wrap_angle(*x + *delta);
  return true;
}
bool AngleManifold::PlusJacobian(const double*, double* jacobian) const {
  *jacobian = 1.0;
  return true;
}
bool AngleManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  *y_minus_x = wrap_angle(*y - *x);
  return true;
}
bool AngleManifold::MinusJacobian(const double*, double* jacobian) const {
  *jacobian = 1.0;
  return true;
}

}  // namespace strata::estimation::detail
