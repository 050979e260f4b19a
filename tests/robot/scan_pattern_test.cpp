#include <gtest/gtest.h>

#include <strata/robot/robot_model.hpp>
#include <strata/robot/scan_assembler.hpp>
#include <strata/robot/scan_pattern.hpp>

#include "robot/robot_fixtures.hpp"

namespace strata::robot {
namespace {

TEST(ScanPattern, PaperDefaultsGive324LinesAnd58644Beams) {
  const RobotModel m = load_robot_model(test::pioneer_urdf());
  const data::TiltScanPattern p = scan_pattern_for(m.laser());
  EXPECT_EQ(p.beams, 181);
  EXPECT_NEAR(p.field_of_view, M_PI, 1e-12);
  const std::vector<LineCommand> lines = scan_lines(p, m);
  ASSERT_EQ(lines.size(), 324u);
  EXPECT_EQ(lines.size() * static_cast<std::size_t>(p.beams), 58644u);
  EXPECT_NEAR(lines.front().tilt, -40.0 * M_PI / 180, 1e-12);
  EXPECT_NEAR(lines[80].tilt, 40.0 * M_PI / 180, 1e-9);
  EXPECT_DOUBLE_EQ(lines[81].pan, M_PI / 2);
  EXPECT_NEAR(lines[3 * 81].pan, -M_PI / 2, 1e-12);  // 270 degrees wrapped into the limits
  for (const auto& l : lines) {
    EXPECT_GE(l.pan, m.pan_joint().lower);
    EXPECT_LE(l.pan, m.pan_joint().upper);
  }
}

TEST(ScanPattern, LimitsAreChecked) {
  const RobotModel m = load_robot_model(test::pioneer_urdf());
  data::TiltScanPattern p = scan_pattern_for(m.laser());
  p.tilt_max = 1.2;  // beyond the 0.8727 rad tilt limit
  EXPECT_NE(validate(p, m).find("tilt_joint"), std::string::npos);
  EXPECT_THROW(scan_lines(p, m), std::invalid_argument);
}

TEST(ScanAssembler, PointsFollowForwardKinematics) {
  const RobotModel m = parse_robot_model(test::mast_robot_urdf(), "mast_bot.urdf");
  const std::vector<Eigen::Vector3f> dirs = beam_directions(m.laser());
  ASSERT_EQ(dirs.size(), 271u);
  ScanAssembler a(m);
  std::vector<float> ranges(dirs.size(), 2.0f);
  ranges[0] = 0.01f;  // closer than min_range: dropped
  ranges[1] = 25.0f;  // beyond max_range: dropped
  ranges[2] = NAN;
  const LineCommand line{1.0, -0.5};
  a.add_line(line, ranges);
  ASSERT_EQ(a.points().size(), dirs.size() - 3);
  const Eigen::Isometry3d T_sensor_laser =
      m.T_base_sensor().inverse() * m.T_base_laser(line.pan, line.tilt);
  for (std::size_t i = 3; i < dirs.size(); ++i) {
    const Eigen::Vector3d expected = T_sensor_laser * (2.0 * dirs[i].cast<double>());
    EXPECT_LT((a.points()[i - 3].cast<double>() - expected).norm(), 1e-5);
  }
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.translation() << 3, 4, 0.5;
  const data::Scan s = a.finish(T_world_base, 12.5);
  EXPECT_EQ(s.points.size(), dirs.size() - 3);
  EXPECT_TRUE(s.T_world_sensor.isApprox(T_world_base * m.T_base_sensor()));
  EXPECT_DOUBLE_EQ(s.stamp, 12.5);
  EXPECT_TRUE(a.points().empty());
  EXPECT_THROW(a.add_line(line, std::vector<float>(5, 1.0f)), std::invalid_argument);
}

}  // namespace
}  // namespace strata::robot
