#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <strata/data/parse_error.hpp>
#include <strata/data/scan_log.hpp>
#include <strata/sim/scan_drive.hpp>
#include <strata/sim/world.hpp>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::sim {
namespace {

void expect_same_trajectory(const data::Trajectory& a, const data::Trajectory& b) {
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].stamp, b.poses[i].stamp);
    EXPECT_EQ(a.poses[i].position, b.poses[i].position);
    EXPECT_EQ(a.poses[i].orientation.coeffs(), b.poses[i].orientation.coeffs());
  }
}

void expect_same_log(const data::ScanLog& a, const data::ScanLog& b) {
  ASSERT_EQ(a.scans.size(), b.scans.size());
  for (std::size_t i = 0; i < a.scans.size(); ++i) {
    EXPECT_EQ(a.scans[i].points, b.scans[i].points) << "scan " << i;  // bit for bit
    EXPECT_EQ(a.scans[i].stamp, b.scans[i].stamp);
    EXPECT_EQ(a.scans[i].T_world_sensor.matrix(), b.scans[i].T_world_sensor.matrix());
  }
  expect_same_trajectory(a.odometry, b.odometry);
  ASSERT_EQ(a.ground_truth.has_value(), b.ground_truth.has_value());
  if (a.ground_truth) expect_same_trajectory(*a.ground_truth, *b.ground_truth);
  ASSERT_EQ(a.sensor.T_base_sensor.size(), b.sensor.T_base_sensor.size());
  for (std::size_t i = 0; i < a.sensor.T_base_sensor.size(); ++i) {
    EXPECT_EQ(a.sensor.T_base_sensor[i].matrix(), b.sensor.T_base_sensor[i].matrix());
  }
  EXPECT_EQ(a.sensor.range_sigma, b.sensor.range_sigma);
  EXPECT_EQ(a.sensor.min_range, b.sensor.min_range);
  EXPECT_EQ(a.sensor.max_range, b.sensor.max_range);
  EXPECT_EQ(a.sensor.robot, b.sensor.robot);
  EXPECT_EQ(a.sensor.base_height, b.sensor.base_height);
}

TEST(ScanLog, SimulatedDriveRoundTripIsExact) {
  const auto dir = test::temp_dir("scanlog");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  SimulatedRobot robot(rc, robot::load_robot_model(test::pioneer_urdf()), -2, -1, 0.2);
  ScanDriveParams p;
  p.scan_every = 1.5;
  p.pattern.pan_count = 2;  // smaller scans keep the test quick
  const ScanDriveResult r = drive_and_scan(robot, {{2.0, 0.0}, {2.0, 1.5}}, p);
  EXPECT_EQ(r.stop.reason, robot::StopReason::reached) << r.stop.detail;
  EXPECT_EQ(r.waypoints_reached, 2u);
  EXPECT_NEAR(r.distance, 3.5, 1e-9);
  ASSERT_EQ(r.log.scans.size(), 4u);  // start, after 1.5 m, after 3 m, end
  ASSERT_TRUE(r.log.ground_truth);
  EXPECT_EQ(r.log.sensor.robot, "pioneer2at");
  // The height of the base origin above the wheels' contact: the Pioneer's wheel radius.
  ASSERT_TRUE(r.log.sensor.base_height);
  EXPECT_DOUBLE_EQ(*r.log.sensor.base_height, -robot.model().ground_z());
  EXPECT_NEAR(*r.log.sensor.base_height, 0.11, 1e-9);

  const std::string log_dir = (dir / "log").string();
  data::write_scan_log(log_dir, r.log);
  EXPECT_TRUE(std::filesystem::exists(dir / "log" / "scans" / "000003.pcd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "log" / "ground_truth.tum"));
  const data::ScanLog back = data::read_scan_log(log_dir);
  expect_same_log(r.log, back);
  // Writing what was read gives the same files again.
  data::write_scan_log((dir / "again").string(), back);
  expect_same_log(back, data::read_scan_log((dir / "again").string()));
}

TEST(ScanLog, PerScanSensorTransformsAndErrors) {
  const auto dir = test::temp_dir("scanlog");
  data::ScanLog log;
  Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity(), T2 = Eigen::Isometry3d::Identity();
  T2.translation() << 0.1, 0.2, 1.0 / 3.0;
  T2.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  data::add_scan(log, {{1, 2, 3}}, 0.5, T1, T1);
  data::add_scan(log, {{4, 5, 6}, {7, 8, 9}}, 1.0, T2, T2);
  ASSERT_EQ(log.sensor.T_base_sensor.size(), 2u);
  EXPECT_FALSE(log.ground_truth);
  data::write_scan_log((dir / "log").string(), log);
  expect_same_log(log, data::read_scan_log((dir / "log").string()));

  std::filesystem::remove(dir / "log" / "scans" / "000001.pcd");
  EXPECT_THROW(data::read_scan_log((dir / "log").string()), data::ParseError);
  std::ofstream(dir / "log" / "sensor.yaml") << "format: something_else\n";
  try {
    data::read_scan_log((dir / "log").string());
    FAIL();
  } catch (const data::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor.yaml"), std::string::npos) << e.what();
  }
  log.odometry.poses.pop_back();
  EXPECT_THROW(data::write_scan_log((dir / "bad").string(), log), std::invalid_argument);
}

}  // namespace
}  // namespace strata::sim
