#include <strata/estimation/edge_residuals.hpp>

#include "residual_functors.hpp"

namespace strata::estimation {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix2d rot2(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

}  // namespace

Eigen::Vector3d planar_vector(const Eigen::Isometry3d& T) {
  return {T.translation().x(), T.translation().y(), yaw_of(T)};
}

ChordalResidual3d chordal_residual_3d(const Eigen::Isometry3d& T_ij, const SeSyncWeights& w,
                                      const Eigen::Isometry3d& T_i, const Eigen::Isometry3d& T_j) {
  const double sk = std::sqrt(w.kappa), st = std::sqrt(w.tau);
  const Eigen::Matrix3d& R_i = T_i.linear();
  const Eigen::Matrix3d& R_j = T_j.linear();
  const Eigen::Matrix3d RiRij = R_i * T_ij.linear();
  const Eigen::Vector3d a = R_i * T_ij.translation();
  ChordalResidual3d out;
  Eigen::Map<Eigen::Matrix3d>(out.r.data()) = sk * (R_j - RiRij);  // column-major vec()
  out.r.tail<3>() = st * (T_j.translation() - T_i.translation() - a);
  out.J_i.setZero();
  out.J_j.setZero();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d E = skew(Eigen::Vector3d::Unit(k));
    Eigen::Map<Eigen::Matrix3d>(out.J_j.col(3 + k).data()) = sk * E * R_j;
    Eigen::Map<Eigen::Matrix3d>(out.J_i.col(3 + k).data()) = -sk * E * RiRij;
  }
  out.J_j.block<3, 3>(9, 0) = st * Eigen::Matrix3d::Identity();
  out.J_i.block<3, 3>(9, 0) = -st * Eigen::Matrix3d::Identity();
  out.J_i.block<3, 3>(9, 3) = st * skew(a);  // d(-R_i t_ij)/dw_i = [R_i t_ij]x
  return out;
}

ChordalResidual2d chordal_residual_2d(const Eigen::Vector3d& z_ij, const SeSyncWeights& w,
                                      const Eigen::Vector3d& x_i, const Eigen::Vector3d& x_j) {
  const double sk = std::sqrt(w.kappa), st = std::sqrt(w.tau);
  Eigen::Matrix2d S;
  S << 0.0, -1.0, 1.0, 0.0;
  const Eigen::Matrix2d R_i = rot2(x_i.z()), R_j = rot2(x_j.z()), R_ij = rot2(z_ij.z());
  const Eigen::Vector2d a = R_i * z_ij.head<2>();
  ChordalResidual2d out;
  Eigen::Map<Eigen::Matrix2d>(out.r.data()) = sk * (R_j - R_i * R_ij);
  out.r.tail<2>() = st * (x_j.head<2>() - x_i.head<2>() - a);
  out.J_i.setZero();
  out.J_j.setZero();
  Eigen::Map<Eigen::Matrix2d>(out.J_j.col(2).data()) = sk * R_j * S;
  Eigen::Map<Eigen::Matrix2d>(out.J_i.col(2).data()) = -sk * R_i * S * R_ij;
  out.J_j.block<2, 2>(4, 0) = st * Eigen::Matrix2d::Identity();
  out.J_i.block<2, 2>(4, 0) = -st * Eigen::Matrix2d::Identity();
  out.J_i.block<2, 1>(4, 2) = -st * R_i * S * z_ij.head<2>();
  return out;
}

Eigen::Matrix<double, 6, 1> mahalanobis_error_3d(const Eigen::Isometry3d& T_ij,
                                                 const Eigen::Isometry3d& T_i,
                                                 const Eigen::Isometry3d& T_j) {
  const Eigen::Quaterniond q_i(T_i.linear()), q_j(T_j.linear()), q_ij(T_ij.linear());
  const Eigen::Vector3d t_i = T_i.translation(), t_j = T_j.translation();
  Eigen::Matrix<double, 6, 1> e;
  detail::mahalanobis_error_3d<double>(q_ij, T_ij.translation(), q_i.coeffs().data(), t_i.data(),
                                       q_j.coeffs().data(), t_j.data(), e.data());
  return e;
}

Eigen::Vector3d mahalanobis_error_2d(const Eigen::Vector3d& z_ij, const Eigen::Vector3d& x_i,
                                     const Eigen::Vector3d& x_j) {
  Eigen::Vector3d e;
  detail::mahalanobis_error_2d<double>(z_ij, x_i.data(), &x_i.z(), x_j.data(), &x_j.z(), e.data());
  return e;
}

Eigen::Matrix<double, 6, 1> g2o_error(const PoseGraph& graph, const PoseGraphEdge& edge) {
  const Eigen::Isometry3d& T_i = graph.nodes[edge.from].T_world_node;
  const Eigen::Isometry3d& T_j = graph.nodes[edge.to].T_world_node;
  Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Isometry3d delta = edge.T_from_to.inverse() * (T_i.inverse() * T_j);
  if (graph.dimension == 2) {  // g2o EdgeSE2: (t, normalised angle) of the same delta
    e.head<3>() = planar_vector(delta);
    return e;
  }
  Eigen::Quaterniond q(delta.linear());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  e.head<3>() = delta.translation();  // g2o EdgeSE3: toVectorMQT(T_ij^-1 T_i^-1 T_j)
  e.tail<3>() = q.vec();
  return e;
}

double edge_chi2(const PoseGraph& graph, const PoseGraphEdge& edge) {
  const int n = pose_dof(graph);
  const Eigen::VectorXd e = g2o_error(graph, edge).head(n);
  return e.dot(edge.information.topLeftCorner(n, n) * e);
}

}  // namespace strata::estimation
