#include <gtest/gtest.h>

#include <cmath>
#include <strata/data/analytic_scene.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/world.hpp>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::sim {
namespace {

// The same room as box_room_models(), as exact boxes.
data::AnalyticScene box_room_truth() {
  data::AnalyticScene s;
  s.boxes = {{{-3.2, -2.2, -0.2}, {3.2, 2.2, 0.0}}, {{-3.2, -2.2, 2.5}, {3.2, 2.2, 2.7}},
             {{3.0, -2.2, 0.0}, {3.2, 2.2, 2.5}},   {{-3.2, -2.2, 0.0}, {-3.0, 2.2, 2.5}},
             {{-3.0, 2.0, 0.0}, {3.0, 2.2, 2.5}},   {{-3.0, -2.2, 0.0}, {3.0, -2.0, 2.5}}};
  return s;
}

// Both robots: the shipped Pioneer and the mast robot of another shape (base_footprint root,
// continuous pan, tilt about -y, 271-beam laser with 2 cm noise and a sensor pose offset).
class LidarRobots : public ::testing::TestWithParam<bool> {
 protected:
  robot::RobotModel model() const {
    return GetParam() ? robot::load_robot_model(test::pioneer_urdf())
                      : robot::parse_robot_model(test::mast_robot_urdf(), "mast_bot.urdf");
  }
};

TEST_P(LidarRobots, BoxRoomRangesAreTruthPlusSensorNoise) {
  const auto dir = test::temp_dir("lidar");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  const robot::RobotModel m = model();
  const double sigma = m.laser().noise_stddev;
  const auto lines = robot::scan_lines(robot::scan_pattern_for(m.laser()), m);
  Eigen::Isometry3d T_world_base(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  T_world_base.translation() << 0.5, -0.4, -m.ground_z();
  const std::vector<float> ranges = simulate_ranges(rc, m, lines, T_world_base);
  ASSERT_EQ(ranges.size(), lines.size() * static_cast<std::size_t>(m.laser().samples));

  const data::AnalyticScene truth = box_room_truth();
  const std::vector<Eigen::Vector3f> beams = robot::beam_directions(m.laser());
  double sum = 0, sum2 = 0, worst = 0;
  std::size_t n = 0;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const Eigen::Isometry3d T = T_world_base * m.T_base_laser(lines[l].pan, lines[l].tilt);
    for (std::size_t b = 0; b < beams.size(); ++b) {
      const Eigen::Vector3d d = T.linear() * beams[b].cast<double>();
      const auto r_true = truth.cast(T.translation(), d, 30.0);
      ASSERT_TRUE(r_true) << "closed room: every beam hits";
      const double e = ranges[l * beams.size() + b] - *r_true;
      sum += e;
      sum2 += e * e;
      worst = std::max(worst, std::abs(e));
      ++n;
    }
  }
  const double mean = sum / static_cast<double>(n);
  const double sd = std::sqrt(sum2 / static_cast<double>(n) - mean * mean);
  EXPECT_LT(std::abs(mean), 0.05 * sigma);
  EXPECT_NEAR(sd, sigma, 0.05 * sigma);
  EXPECT_LT(worst, 6.0 * sigma);

  // Without noise the ranges match the truth to float precision.
  LidarParams exact;
  exact.noise = false;
  const std::vector<float> clean = simulate_ranges(rc, m, lines, T_world_base, exact);
  const Eigen::Isometry3d T0 = T_world_base * m.T_base_laser(lines[100].pan, lines[100].tilt);
  for (std::size_t b = 0; b < beams.size(); ++b) {
    const auto r = truth.cast(T0.translation(), T0.linear() * beams[b].cast<double>(), 30.0);
    EXPECT_NEAR(clean[100 * beams.size() + b], *r, 2e-4);
  }
  // The same seed gives the same scan, serial or parallel.
  LidarParams serial;
  serial.parallel = false;
  EXPECT_EQ(simulate_ranges(rc, m, lines, T_world_base, serial), ranges);
}

INSTANTIATE_TEST_SUITE_P(BothRobots, LidarRobots, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return i.param ? "pioneer" : "mast_bot";
                         });

TEST(Lidar, ScanPointsLieOnTheRoomSurfaces) {
  const auto dir = test::temp_dir("lidar");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  const robot::RobotModel m = robot::load_robot_model(test::pioneer_urdf());
  const auto lines = robot::scan_lines(robot::scan_pattern_for(m.laser()), m);
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.translation() << 0, 0, 0.11;
  LidarParams exact;
  exact.noise = false;
  const data::Scan s = simulate_scan(rc, m, lines, T_world_base, exact, 3.0);
  EXPECT_EQ(s.points.size(), 58644u);  // every return is within 0.1 .. 30 m
  EXPECT_TRUE(s.T_world_sensor.isApprox(T_world_base * m.T_base_sensor()));
  for (const Eigen::Vector3f& p : s.points) {
    const Eigen::Vector3d w = s.T_world_sensor * p.cast<double>();
    const double d = std::min({std::abs(w.x() - 3.0), std::abs(w.x() + 3.0), std::abs(w.y() - 2.0),
                               std::abs(w.y() + 2.0), std::abs(w.z()), std::abs(w.z() - 2.5)});
    ASSERT_LT(d, 1e-3) << w.transpose();
  }
}

}  // namespace
}  // namespace strata::sim
