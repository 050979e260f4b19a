#pragma once
// Internal: the one residual of the refinement, a signed distance to a plane.

#include <ceres/rotation.h>

#include <Eigen/Core>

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
// Omega is a rotation vector (ceres::AngleAxisRotatePoint), exact away from 0 as well; automatic
// differentiation gives the Jacobian. The robust loss (Huber or Cauchy) wraps r.
struct PlaneResidual {
  Eigen::Vector3d p0;  ///< Source point under the round's starting pose (target frame) [m].
  Eigen::Vector3d q;   ///< A point of the plane [m].
  Eigen::Vector3d n;   ///< Unit normal.

  template <typename T>
  bool operator()(const T* delta, T* residual) const {
    const T p[3] = {T(p0.x()), T(p0.y()), T(p0.z())};
    T rp[3];
    ceres::AngleAxisRotatePoint(delta, p, rp);
    residual[0] = T(n.x()) * (rp[0] + delta[3] - T(q.x())) +
                  T(n.y()) * (rp[1] + delta[4] - T(q.y())) +
                  T(n.z()) * (rp[2] + delta[5] - T(q.z()));
    return true;
  }
};

}  // namespace strata::estimation::detail
