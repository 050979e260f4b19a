#include <gtest/gtest.h>

#include <random>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/trajectory.hpp>

#include "test_support.hpp"

namespace strata::data {
namespace {

TEST(Trajectory, TumRoundTripIsExact) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  Trajectory t;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    t.poses.push_back({0.1 * i + 1e-7, Eigen::Vector3d(u(rng), u(rng), u(rng)), q});
  }
  const auto dir = test::temp_dir("tum");
  const std::string path = (dir / "t.tum").string();
  write_tum(path, t);
  const Trajectory back = read_tum(path);
  ASSERT_EQ(back.poses.size(), t.poses.size());
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    EXPECT_EQ(back.poses[i].stamp, t.poses[i].stamp);
    EXPECT_EQ(back.poses[i].position, t.poses[i].position);
    EXPECT_EQ(back.poses[i].orientation.coeffs(), t.poses[i].orientation.coeffs());
  }
}

TEST(Trajectory, PoseToIsometryMatchesComponents) {
  const StampedPose p{2.0, Eigen::Vector3d(1, 2, 3),
                      Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))};
  const Eigen::Vector3d x = p.T_world_body() * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(x.x(), 1 + std::cos(0.5), 1e-12);
  EXPECT_NEAR(x.y(), 2 + std::sin(0.5), 1e-12);
  EXPECT_NEAR(x.z(), 3, 1e-12);
}

TEST(Trajectory, MalformedLineNamesFileAndLine) {
  const auto dir = test::temp_dir("tum");
  const std::string path = (dir / "bad.tum").string();
  write_file_atomically(path, "# header\n0 0 0 0 0 0 0 1\n1 0 0 zero 0 0 0 1\n");
  try {
    read_tum(path);
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.tum:3:"), std::string::npos) << e.what();
  }
  write_file_atomically(path, "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0\n");
  EXPECT_THROW(read_tum(path), ParseError);
  write_file_atomically(path, "0 0 0 0 0 0 0 2\n");
  EXPECT_THROW(read_tum(path), ParseError);
  write_file_atomically(path, "1 0 0 0 0 0 0 1\n0 0 0 0 0 0 0 1\n");
  EXPECT_THROW(read_tum(path), ParseError);
  write_file_atomically(path, "0 nan 0 0 0 0 0 1\n");
  EXPECT_THROW(read_tum(path), ParseError);
}

}  // namespace
}  // namespace strata::data
