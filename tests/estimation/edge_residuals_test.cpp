#include <gtest/gtest.h>

#include <random>
#include <strata/estimation/edge_residuals.hpp>
#include <strata/estimation/se_sync_objective.hpp>

#include "estimation/synthetic_graphs.hpp"

namespace strata::estimation {
namespace {

Eigen::Isometry3d retract(const Eigen::Isometry3d& T, const Eigen::Matrix<double, 6, 1>& d) {
  Eigen::Isometry3d out = T;  // the documented tangent convention: (dt, w), R <- Exp(w) R
  out.translation() += d.head<3>();
  const Eigen::Vector3d w = d.tail<3>();
  if (w.norm() > 0)
    out.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * T.linear();
  return out;
}

TEST(EdgeResiduals, Chordal3dJacobiansMatchCentralDifferences) {
  std::mt19937 rng(3);
  const SeSyncWeights w{2.5, 7.0};
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Isometry3d T_i = test::random_step(3, rng), T_j = test::random_step(3, rng);
    const Eigen::Isometry3d T_ij = test::random_step(3, rng);
    const ChordalResidual3d c = chordal_residual_3d(T_ij, w, T_i, T_j);
    const double h = 1e-6;
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
      d(k) = h;
      const Eigen::Matrix<double, 12, 1> di =
          (chordal_residual_3d(T_ij, w, retract(T_i, d), T_j).r -
           chordal_residual_3d(T_ij, w, retract(T_i, -d), T_j).r) /
          (2 * h);
      const Eigen::Matrix<double, 12, 1> dj =
          (chordal_residual_3d(T_ij, w, T_i, retract(T_j, d)).r -
           chordal_residual_3d(T_ij, w, T_i, retract(T_j, -d)).r) /
          (2 * h);
      EXPECT_LT((di - c.J_i.col(k)).norm(), 1e-7) << "J_i column " << k;
      EXPECT_LT((dj - c.J_j.col(k)).norm(), 1e-7) << "J_j column " << k;
    }
  }
}

TEST(EdgeResiduals, Chordal2dJacobiansMatchCentralDifferences) {
  const SeSyncWeights w{3.0, 0.5};
  const Eigen::Vector3d z(0.7, -0.2, 0.4), x_i(1.0, 2.0, 0.3), x_j(1.5, 2.5, -2.9);
  const ChordalResidual2d c = chordal_residual_2d(z, w, x_i, x_j);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(k);
    const Eigen::Matrix<double, 6, 1> di =
        (chordal_residual_2d(z, w, x_i + d, x_j).r - chordal_residual_2d(z, w, x_i - d, x_j).r) /
        (2 * h);
    const Eigen::Matrix<double, 6, 1> dj =
        (chordal_residual_2d(z, w, x_i, x_j + d).r - chordal_residual_2d(z, w, x_i, x_j - d).r) /
        (2 * h);
    EXPECT_LT((di - c.J_i.col(k)).norm(), 1e-7);
    EXPECT_LT((dj - c.J_j.col(k)).norm(), 1e-7);
  }
}

TEST(EdgeResiduals, ChordalResidualSquaredIsTheSeSyncTerm) {
  std::mt19937 rng(5);
  PoseGraphEdge e;
  e.T_from_to = test::random_step(3, rng);
  const Eigen::Isometry3d T_i = test::random_step(3, rng), T_j = test::random_step(3, rng);
  const SeSyncWeights w{1.5, 4.0};
  EXPECT_NEAR(chordal_residual_3d(e.T_from_to, w, T_i, T_j).r.squaredNorm(),
              se_sync_edge_term(e, w, T_i, T_j), 1e-12);
  EXPECT_LT(chordal_residual_3d(e.T_from_to, w, T_i, T_i * e.T_from_to).r.norm(), 1e-12);
}

TEST(EdgeResiduals, SeSyncWeightsFromInformation) {
  PoseGraphEdge e;
  e.information.setZero();
  e.information.diagonal() << 10, 20, 40, 100, 200, 400;
  const SeSyncWeights w = se_sync_weights(e, 3);
  EXPECT_NEAR(w.tau, 3.0 / (0.1 + 0.05 + 0.025), 1e-12);
  EXPECT_NEAR(w.kappa, 3.0 / (2.0 * (0.01 + 0.005 + 0.0025)), 1e-12);
  PoseGraphEdge e2;
  e2.information.setZero();
  e2.information.topLeftCorner<3, 3>() << 4, 0, 0, 0, 4, 0, 0, 0, 9;
  const SeSyncWeights w2 = se_sync_weights(e2, 2);
  EXPECT_NEAR(w2.tau, 4.0, 1e-12);
  EXPECT_NEAR(w2.kappa, 9.0, 1e-12);
}

TEST(EdgeResiduals, MahalanobisErrorOfKnownDiscrepancies) {
  // T_j rotated by a about z beyond the measurement: rotational error 2 sin(a/2) about z.
  const Eigen::Isometry3d T_ij = planar_pose(1.0, 0.0, 0.0);
  const double a = 0.3;
  const Eigen::Isometry3d T_j = planar_pose(1.0, 0.0, a);
  const Eigen::Matrix<double, 6, 1> e =
      mahalanobis_error_3d(T_ij, Eigen::Isometry3d::Identity(), T_j);
  EXPECT_LT(e.head<3>().norm(), 1e-12);
  EXPECT_NEAR(std::abs(e(5)), 2 * std::sin(a / 2), 1e-12);
  // A translation offset d of T_j, seen from a node rotated by 90 degrees.
  const Eigen::Isometry3d T_i = planar_pose(0.0, 0.0, M_PI / 2);
  const Eigen::Isometry3d T_j2 = planar_pose(0.0, 1.0 + 0.2, M_PI / 2);  // 0.2 m too far along y
  const Eigen::Matrix<double, 6, 1> e2 = mahalanobis_error_3d(T_ij, T_i, T_j2);
  EXPECT_NEAR(e2(0), 0.2, 1e-12);
  EXPECT_NEAR(e2.tail<3>().norm(), 0.0, 1e-12);
  const Eigen::Vector3d e3 = mahalanobis_error_2d({1.0, 0.0, 3.0}, {0, 0, 0}, {1.0, 0.0, -3.0});
  EXPECT_NEAR(e3(2), 2 * M_PI - 6.0, 1e-12);  // wrapped through +-pi
}

TEST(EdgeResiduals, Chi2UsesTheG2oConvention) {
  PoseGraph g;
  g.nodes = {{0, Eigen::Isometry3d::Identity()}, {1, planar_pose(1.0, 0.0, 0.2)}};
  PoseGraphEdge e;
  e.from = 0;
  e.to = 1;
  e.T_from_to = planar_pose(1.0, 0.0, 0.0);
  e.information.setIdentity();
  e.information(5, 5) = 100.0;
  g.edges = {e};
  // g2o's rotational error is vec(q) = sin(0.1) about z.
  EXPECT_NEAR(edge_chi2(g, e), 100.0 * std::sin(0.1) * std::sin(0.1), 1e-12);
}

TEST(EdgeResiduals, Chi2In2dIsInTheMeasurementFrame) {
  // g2o's EdgeSE2 error lives in the frame of the measured pose: 0.1 m along the world's y after
  // a measured quarter turn is 0.1 m along that pose's x, which carries the information 100.
  PoseGraph g;
  g.dimension = 2;
  g.nodes = {{0, Eigen::Isometry3d::Identity()}, {1, planar_pose(1.0, 0.1, M_PI / 2)}};
  PoseGraphEdge e;
  e.from = 0;
  e.to = 1;
  e.T_from_to = planar_pose(1.0, 0.0, M_PI / 2);
  e.information.setZero();
  e.information.diagonal().head<3>() << 100.0, 1.0, 1.0;
  g.edges = {e};
  EXPECT_NEAR(edge_chi2(g, e), 1.0, 1e-12);
}

}  // namespace
}  // namespace strata::estimation
