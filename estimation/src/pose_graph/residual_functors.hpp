#pragma once
// Internal: the mahalanobis residuals as templates, for Ceres' automatic differentiation and for
// plain double evaluation. Eigen only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace strata::estimation::detail {

template <typename T>
T wrap_angle(const T& a) {
  // Into [-pi, pi): the ceres slam_2d example's normalisation.
  using std::floor;
  const T two_pi(2.0 * M_PI);
  return a - two_pi * floor((a + T(M_PI)) / two_pi);
}

// Ceres pose_graph_3d (pose_graph_3d_error_term.h): e = [R_a^T (p_b - p_a) - p_ab;
// 2 vec(q_ab_measured * q_ab_estimated^-1)].
template <typename T>
void mahalanobis_error_3d(const Eigen::Quaterniond& q_ab, const Eigen::Vector3d& p_ab,
                          const T* q_a_ptr, const T* p_a_ptr, const T* q_b_ptr, const T* p_b_ptr,
                          T* e_ptr) {
  const Eigen::Map<const Eigen::Quaternion<T>> q_a(q_a_ptr);
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(p_a_ptr);
  const Eigen::Map<const Eigen::Quaternion<T>> q_b(q_b_ptr);
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_b(p_b_ptr);
  const Eigen::Quaternion<T> q_a_inv = q_a.conjugate();
  const Eigen::Quaternion<T> q_ab_est = q_a_inv * q_b;
  const Eigen::Matrix<T, 3, 1> p_ab_est = q_a_inv * (p_b - p_a);
  const Eigen::Quaternion<T> dq = q_ab.template cast<T>() * q_ab_est.conjugate();
  Eigen::Map<Eigen::Matrix<T, 6, 1>> e(e_ptr);
  e.template head<3>() = p_ab_est - p_ab.template cast<T>();
  e.template tail<3>() = T(2.0) * dq.vec();
}

// 2D: [R_a^T (p_b - p_a) - p_ab; wrap(theta_b - theta_a - theta_ab)].
template <typename T>
void mahalanobis_error_2d(const Eigen::Vector3d& z, const T* p_a, const T* th_a, const T* p_b,
                          const T* th_b, T* e) {
  using std::cos;
  using std::sin;
  const T c = cos(*th_a), s = sin(*th_a);
  const T dx = p_b[0] - p_a[0], dy = p_b[1] - p_a[1];
  e[0] = c * dx + s * dy - T(z.x());
  e[1] = -s * dx + c * dy - T(z.y());
  e[2] = wrap_angle(*th_b - *th_a - T(z.z()));
}

}  // namespace strata::estimation::detail
