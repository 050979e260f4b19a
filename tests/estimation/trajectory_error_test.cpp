#include <gtest/gtest.h>

#include <strata/estimation/trajectory_error.hpp>

#include "estimation/synthetic_graphs.hpp"

namespace strata::estimation {
namespace {

TEST(ErrorStats, KnownValues) {
  const ErrorStats s = error_stats({3.0, 1.0, 4.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(error_stats({5.0, 1.0, 2.0}).median, 2.0);
  EXPECT_EQ(error_stats({}).count, 0u);
}

TEST(Umeyama, RecoversAKnownTransformBothWays) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<Eigen::Vector3d> src, dst;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(3.0, -7.0, 1.5);
  for (int i = 0; i < 50; ++i) {
    src.emplace_back(u(rng), u(rng), u(rng));
    dst.push_back(T * src.back());
  }
  EXPECT_TRUE(umeyama_alignment(src, dst).isApprox(T, 1e-12));
  EXPECT_TRUE(umeyama_alignment(dst, src).isApprox(T.inverse(), 1e-12));
  EXPECT_THROW(umeyama_alignment({src[0], src[1]}, {dst[0], dst[1]}), std::invalid_argument);
}

TEST(TrajectoryError, ApeOfAKnownOffsetAndItsAlignment) {
  const test::SyntheticGraph s = test::make_graph(3, 40, 0, 0.0, 0.0);
  std::vector<Eigen::Isometry3d> estimate;
  const Eigen::Vector3d offset(0.3, -0.4, 0.0);  // 0.5 m in the world frame
  for (const auto& T : s.truth) estimate.push_back(Eigen::Translation3d(offset) * T);
  const TrajectoryError plain = trajectory_error(estimate, s.truth);
  EXPECT_NEAR(plain.ape.rmse, 0.5, 1e-12);
  EXPECT_NEAR(plain.ape.median, 0.5, 1e-12);
  EXPECT_NEAR(plain.ape.max, 0.5, 1e-12);
  EXPECT_NEAR(plain.rpe.max, 0.0, 1e-12);  // a constant offset leaves relative motion intact
  const TrajectoryError aligned = trajectory_error(estimate, s.truth, {true});
  EXPECT_NEAR(aligned.ape.max, 0.0, 1e-9);
  EXPECT_NEAR((aligned.T_reference_estimate.translation() + offset).norm(), 0.0, 1e-9);
}

TEST(TrajectoryError, RpeSeesAOneStepJump) {
  const test::SyntheticGraph s = test::make_graph(2, 10, 0, 0.0, 0.0);
  std::vector<Eigen::Isometry3d> estimate = s.truth;
  for (std::size_t i = 5; i < estimate.size(); ++i)
    estimate[i].translation() += Eigen::Vector3d(0.0, 0.0, 0.2);
  const TrajectoryError e = trajectory_error(estimate, s.truth);
  EXPECT_NEAR(e.rpe.max, 0.2, 1e-12);
  EXPECT_EQ(e.rpe.count, 9u);
  EXPECT_NEAR(e.rpe.rmse, std::sqrt(0.04 / 9.0), 1e-12);
  EXPECT_THROW(trajectory_error(estimate, {}), std::invalid_argument);
}

}  // namespace
}  // namespace strata::estimation
