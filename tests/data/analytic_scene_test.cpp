#include <gtest/gtest.h>

#include <cmath>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>

namespace strata::data {
namespace {

TEST(TiltScanPattern, DefaultIsThePapersPattern) {
  const TiltScanPattern p;
  EXPECT_EQ(tilt_steps(p), 81);
  const auto dirs = tilt_scan_directions(p);
  EXPECT_EQ(dirs.size(), 58644u);  // 4 pan x 81 tilt x 181 beams
  for (const auto& d : dirs) EXPECT_NEAR(d.norm(), 1.0f, 1e-6f);
  // Tilt spans +-40 degrees: the steepest beam elevation is 40 degrees.
  float max_elev = 0;
  for (const auto& d : dirs) max_elev = std::max(max_elev, std::asin(std::abs(d.z())));
  EXPECT_NEAR(max_elev, 40.0 * M_PI / 180, 1e-5);
  TiltScanPattern bad;
  bad.tilt_step = 0;
  EXPECT_THROW(tilt_scan_directions(bad), std::invalid_argument);
}

TEST(AnalyticScene, CastsToTheNearestBox) {
  AnalyticScene s;
  s.boxes.push_back({{2, -1, -1}, {3, 1, 1}});
  s.boxes.push_back({{5, -1, -1}, {6, 1, 1}});
  const auto r = s.cast({0, 0, 0}, {1, 0, 0}, 30);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(*r, 2.0);
  EXPECT_FALSE(s.cast({0, 0, 0}, {-1, 0, 0}, 30));
  EXPECT_FALSE(s.cast({0, 0, 0}, {1, 0, 0}, 1.5));
}

TEST(AnalyticScene, SimulatedRoomScanHasRangesOfTheRoom) {
  AnalyticScene room;
  room.boxes.push_back({{-5, -5, -1}, {5, 5, 0}});  // floor
  room.boxes.push_back({{-5, -5, 3}, {5, 5, 4}});   // ceiling
  room.boxes.push_back({{4, -5, 0}, {5, 5, 3}});    // wall at x = 4
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0, 1);
  const Scan scan =
      simulate_scan(room, pose, {Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 0, -1)}, 30);
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_NEAR(scan.points[0].x(), 4.0f, 1e-6f);
  EXPECT_NEAR(scan.points[1].z(), -1.0f, 1e-6f);
}

}  // namespace
}  // namespace strata::data
