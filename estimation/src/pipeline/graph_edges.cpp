#include "graph_edges.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace strata::estimation::detail {
namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

Matrix6d g2o_information(const Matrix6d& cov) {
  Matrix6d S = Matrix6d::Identity();
  S.bottomRightCorner<3, 3>() *= 0.5;  // q_vec = theta / 2
  const Matrix6d c = S * cov * S.transpose();
  Matrix6d info = c.inverse();
  return 0.5 * (info + info.transpose());
}

Matrix6d right_covariance_of_product(const Matrix6d& cov_left, const Eigen::Isometry3d& A,
                                     const Eigen::Isometry3d& M) {
  // Adjoint of G = M^-1 A for tangents ordered (rotation, translation): [R 0; [t]x R R].
  const Eigen::Isometry3d G = M.inverse() * A;
  Matrix6d Ad = Matrix6d::Zero();
  Ad.topLeftCorner<3, 3>() = G.linear();
  Ad.bottomLeftCorner<3, 3>() = hat(G.translation()) * G.linear();
  Ad.bottomRightCorner<3, 3>() = G.linear();
  const Matrix6d rotation_first = Ad * cov_left * Ad.transpose();
  // Reorder to (translation, rotation).
  Matrix6d P = Matrix6d::Zero();
  P.topRightCorner<3, 3>().setIdentity();
  P.bottomLeftCorner<3, 3>().setIdentity();
  return P * rotation_first * P.transpose();
}

PoseGraphEdge odometry_edge(std::size_t from, std::size_t to, const Eigen::Isometry3d& T_odom_from,
                            const Eigen::Isometry3d& T_odom_to, const OdometryEdgeNoise& n) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.kind = EdgeKind::odometry;
  e.T_from_to = T_odom_from.inverse() * T_odom_to;
  const double d = e.T_from_to.translation().head<2>().norm();
  const double turn = std::abs(std::remainder(yaw_of(T_odom_to) - yaw_of(T_odom_from), 2.0 * M_PI));
  const double st = n.translation_floor + n.translation_per_metre * d;
  const double sy = n.rotation_floor + n.yaw_per_metre * d + n.yaw_per_radian * turn;
  Matrix6d cov = Matrix6d::Zero();
  cov.diagonal() << st * st, st * st, n.vertical * n.vertical, n.tilt * n.tilt, n.tilt * n.tilt,
      sy * sy;
  e.information = g2o_information(cov);
  return e;
}

PoseGraphEdge measured_edge(std::size_t from, std::size_t to, EdgeKind kind,
                            const Eigen::Isometry3d& T_from_to, const Matrix6d& cov,
                            double sigma_translation, double sigma_rotation) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.kind = kind;
  e.T_from_to = T_from_to;
  Matrix6d c = cov;
  c.diagonal().head<3>().array() += sigma_translation * sigma_translation;
  c.diagonal().tail<3>().array() += sigma_rotation * sigma_rotation;
  e.information = g2o_information(c);
  return e;
}

}  // namespace strata::estimation::detail
