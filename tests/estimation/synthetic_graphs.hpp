#pragma once
// Pose graphs with known truth for the estimation tests: a random walk with loop closures whose
// measurements are exact (or noisy with a fixed seed), in 2D or 3D.

#include <gtest/gtest.h>

#include <random>
#include <strata/estimation/pose_graph.hpp>
#include <vector>

namespace strata::test {

struct SyntheticGraph {
  estimation::PoseGraph graph;           ///< Poses: the truth perturbed by `pose_noise`.
  std::vector<Eigen::Isometry3d> truth;  ///< T_world_node per node.
};

inline Eigen::Isometry3d random_step(int dimension, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if (dimension == 2)
    return estimation::planar_pose(1.0 + 0.3 * u(rng), 0.3 * u(rng), 0.5 * u(rng));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.4 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.0 + 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
  return T;
}

inline Eigen::Isometry3d perturb(const Eigen::Isometry3d& T, int dimension, double sigma_t,
                                 double sigma_r, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  if (dimension == 2) {
    const Eigen::Vector3d x(T.translation().x(), T.translation().y(), estimation::yaw_of(T));
    return estimation::planar_pose(x.x() + sigma_t * n(rng), x.y() + sigma_t * n(rng),
                                   x.z() + sigma_r * n(rng));
  }
  const Eigen::Vector3d w(sigma_r * n(rng), sigma_r * n(rng), sigma_r * n(rng));
  Eigen::Isometry3d out = T;
  if (w.norm() > 0)
    out.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * T.linear();
  out.translation() += Eigen::Vector3d(sigma_t * n(rng), sigma_t * n(rng), sigma_t * n(rng));
  return out;
}

/// n nodes along a random walk, odometry between consecutive ones, `loops` loop closures
/// between random node pairs at least 3 apart. Exact measurements; information diag(100 for
/// translation, 400 for rotation). Poses start from the truth perturbed by pose noise.
inline SyntheticGraph make_graph(int dimension, int n, int loops, double pose_sigma_t,
                                 double pose_sigma_r, unsigned seed = 7) {
  std::mt19937 rng(seed);
  SyntheticGraph s;
  s.graph.dimension = dimension;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    if (i > 0) T = T * random_step(dimension, rng);
    s.truth.push_back(T);
  }
  const int dof = dimension == 2 ? 3 : 6;
  Eigen::Matrix<double, 6, 6> info = Eigen::Matrix<double, 6, 6>::Zero();
  for (int k = 0; k < dof; ++k) info(k, k) = k < dimension ? 100.0 : 400.0;
  auto add_edge = [&](int a, int b, estimation::EdgeKind kind) {
    estimation::PoseGraphEdge e;
    e.from = static_cast<std::size_t>(a);
    e.to = static_cast<std::size_t>(b);
    e.kind = kind;
    e.T_from_to = s.truth[e.from].inverse() * s.truth[e.to];
    e.information = info;
    s.graph.edges.push_back(e);
  };
  for (int i = 0; i + 1 < n; ++i) add_edge(i, i + 1, estimation::EdgeKind::odometry);
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int k = 0; k < loops;) {
    const int a = pick(rng), b = pick(rng);
    if (std::abs(a - b) < 3) continue;
    add_edge(std::min(a, b), std::max(a, b), estimation::EdgeKind::loop_closure);
    ++k;
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d P =
        i == 0 ? s.truth[0] : perturb(s.truth[i], dimension, pose_sigma_t, pose_sigma_r, rng);
    s.graph.nodes.push_back({i, P});
  }
  return s;
}

inline void expect_pose_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double rot_tol,
                             double trans_tol) {
  EXPECT_LT((a.translation() - b.translation()).norm(), trans_tol);
  EXPECT_LT(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle(), rot_tol);
}

}  // namespace strata::test
