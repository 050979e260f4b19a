#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::sim {
namespace {

robot::RobotModel pioneer() { return robot::load_robot_model(test::pioneer_urdf()); }

SimRobotParams exact_params() {
  SimRobotParams p;
  p.odometry.translation = 0.0;
  p.odometry.yaw_per_metre = 0.0;
  return p;
}

// Nose-up angle of the base's x axis [rad].
double pitch_up(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x = T.linear().col(0);
  return std::atan2(x.z(), x.head<2>().norm());
}

// Flat ground (top z = 0) from x = -5 to 3, then a ramp of `angle` rising along +x.
std::string ramp_world(const std::filesystem::path& dir, double angle) {
  const double len = 6.0, t = 0.2;
  const Eigen::Vector3d along(std::cos(angle), 0, std::sin(angle)),
      up(-std::sin(angle), 0, std::cos(angle));
  const Eigen::Vector3d c = Eigen::Vector3d(3, 0, 0) + 0.5 * len * along - 0.5 * t * up;
  return test::write_world(
      dir, "ramp.sdf",
      test::aabb_model("ground", -5, -3, -0.2, 3, 3, 0) +
          test::model_xml("ramp", test::pose_xml(c.x(), c.y(), c.z(), 0, -angle, 0),
                          test::box_xml(len, 4, t)));
}

TEST(SimulatedRobot, PitchOnARampEqualsTheRamp) {
  const auto dir = test::temp_dir("simrobot");
  const double angle = 12.0 * M_PI / 180.0;
  const RayCaster rc(load_world(ramp_world(dir, angle)));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  EXPECT_NEAR(pitch_up(r.true_pose_for_evaluation()), 0.0, 1e-6);
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().z(), 0.11, 1e-4);  // wheel radius
  const robot::FollowResult res = r.follow_segment({5.5, 0});
  EXPECT_EQ(res.reason, robot::StopReason::reached) << res.detail;
  EXPECT_NEAR(pitch_up(r.true_pose_for_evaluation()), angle, 1e-4);
  EXPECT_NEAR(pitch_up(r.odometry()), angle, 1e-4);  // the IMU part of odometry
  // On the ramp the ground under the base rises by tan(angle) per metre.
  const Eigen::Vector3d p = r.true_pose_for_evaluation().translation();
  EXPECT_NEAR(p.z(), (p.x() - 3.0) * std::tan(angle) + 0.11 / std::cos(angle), 0.01);
}

TEST(SimulatedRobot, TurnsInPlaceOnARampWithoutFalling) {
  const auto dir = test::temp_dir("simrobot");
  const double angle = 20.0 * M_PI / 180.0;  // below the 25-degree climbing limit
  const RayCaster rc(load_world(ramp_world(dir, angle)));
  SimulatedRobot r(rc, pioneer(), 5.0, 0, 0, exact_params());
  // Across the slope, then down it (odometry frame: the start is the origin): each turn moves
  // the wheels up or down the ramp.
  for (const Eigen::Vector2d& goal : {Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(-0.5, 1.0)}) {
    const robot::FollowResult res = r.follow_segment(goal);
    EXPECT_EQ(res.reason, robot::StopReason::reached) << res.detail;
  }
}

TEST(SimulatedRobot, TooSteepSlopeStopsTheRobot) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(ramp_world(dir, 35.0 * M_PI / 180.0)));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  const robot::FollowResult res = r.follow_segment({6, 0});
  EXPECT_EQ(res.reason, robot::StopReason::too_steep) << res.detail;
  EXPECT_GT(res.distance, 2.5);
  EXPECT_LT(res.distance, 3.5);
}

/// Ground with a 2 m deep pit at x in [3, 6].
std::string pit_world() {
  return test::write_world(test::temp_dir("simrobot"), "pit.sdf",
                           test::aabb_model("ground_a", -5, -3, -2.2, 3, 3, 0) +
                               test::aabb_model("ground_b", 6, -3, -2.2, 10, 3, 0) +
                               test::aabb_model("pit_floor", 3, -3, -2.2, 6, 3, -2.0));
}

TEST(SimulatedRobot, DrivingIntoAnAbysmIsAFall) {
  const RayCaster rc(load_world(pit_world()));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  const robot::FollowResult res = r.follow_segment({8, 0});
  EXPECT_EQ(res.reason, robot::StopReason::fall) << res.detail;
  // The front wheels (0.134 m ahead of the base) reach the edge at x = 3.
  EXPECT_NEAR(res.distance, 3.0 - 0.134, 0.06);
  EXPECT_LT(res.progress, 0.4);
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().z(), 0.11, 1e-4);  // stopped at the edge
}

TEST(SimulatedRobot, DrivingIntoAWallIsACollision) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  const robot::FollowResult res = r.follow_segment({0, 5});  // north wall at y = 2
  EXPECT_EQ(res.reason, robot::StopReason::collision) << res.detail;
  EXPECT_NE(res.detail.find("wall_north"), std::string::npos) << res.detail;
  // The body's side reaches the wall: its half length (0.25 m) short of y = 2.
  EXPECT_NEAR(res.distance, 2.0 - 0.25, 0.06);
  EXPECT_EQ(r.follow_segment({0, 0}).reason, robot::StopReason::reached);
}

TEST(SimulatedRobot, BackingUpKeepsTheHeadingAndStopsAtAWallBehind) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  const robot::FollowResult back = r.follow_segment({-2, 0}, robot::Direction::backward);
  EXPECT_EQ(back.reason, robot::StopReason::reached) << back.detail;
  EXPECT_NEAR(back.distance, 2.0, 0.02);
  const Eigen::Isometry3d& T = r.true_pose_for_evaluation();
  EXPECT_NEAR(T.translation().x(), -2.0, 0.02);
  EXPECT_NEAR(T.linear().col(0).x(), 1.0, 1e-6);  // still facing east: no turn
  // The west wall at x = -3: the rear (0.25 m behind the base) meets it after 0.75 m.
  const robot::FollowResult hit = r.follow_segment({-5, 0}, robot::Direction::backward);
  EXPECT_EQ(hit.reason, robot::StopReason::collision) << hit.detail;
  EXPECT_NE(hit.detail.find("wall_west"), std::string::npos) << hit.detail;
  EXPECT_NEAR(hit.distance, 0.75, 0.06);
}
/// Ground, a 6 cm step at x = 2 and a 10.5 cm one (just over the 10 cm limit) at x = 4.
std::string steps_world() {
  return test::write_world(test::temp_dir("simrobot"), "steps.sdf",
                           test::aabb_model("ground", -5, -3, -0.2, 10, 3, 0) +
                               test::aabb_model("low_step", 2, -3, 0, 10, 3, 0.06) +
                               test::aabb_model("high_step", 4, -3, 0.06, 10, 3, 0.165));
}

TEST(SimulatedRobot, StepsBelowTheLimitAreClimbedHigherOnesStopTheRobot) {
  const RayCaster rc(load_world(steps_world()));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  EXPECT_EQ(r.follow_segment({3, 0}).reason, robot::StopReason::reached);
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().z(), 0.17, 1e-4);
  const robot::FollowResult res = r.follow_segment({8, 0});
  EXPECT_EQ(res.reason, robot::StopReason::collision) << res.detail;
  EXPECT_NEAR(res.distance, 1.0 - 0.134, 0.06);  // front wheels at the step
}

TEST(SimulatedRobot, BadPlacementsFailClearly) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(
      load_world(test::write_world(dir, "w.sdf",
                                   test::aabb_model("ground", -5, -5, -0.2, 5, 5, 0) +
                                       test::aabb_model("pillar", 2, 2, 0, 3, 3, 3))));
  try {
    SimulatedRobot(rc, pioneer(), 20, 0, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("off the world"), std::string::npos) << e.what();
  }
  try {
    SimulatedRobot(rc, pioneer(), 2.5, 2.5, 0, {}, 1.0);  // below the pillar's top, inside it
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inside geometry"), std::string::npos) << e.what();
  }
  try {
    SimulatedRobot(rc, pioneer(), 1.85, 2.5, 0);  // the body overlaps the pillar
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pillar"), std::string::npos) << e.what();
  }
}

TEST(SimulatedRobot, OdometryDriftMatchesTheConfiguredNoise) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(
      test::write_world(dir, "flat.sdf", test::aabb_model("ground", -10, -10, -0.2, 10, 10, 0))));
  const double d = 4.0;
  const int runs = 200;
  SimRobotParams p;  // defaults: 2 % of distance, 1 degree of yaw per metre
  p.step = 0.2;
  double s_dist = 0, s_dist2 = 0, s_yaw = 0, s_yaw2 = 0;
  for (int i = 0; i < runs; ++i) {
    p.seed = 1000 + static_cast<std::uint64_t>(i);
    SimulatedRobot r(rc, pioneer(), -2, 0, 0, p);
    ASSERT_EQ(r.follow_segment({d, 0}).reason, robot::StopReason::reached);
    const Eigen::Isometry3d T_true =
        r.T_world_odom_for_evaluation().inverse() * r.true_pose_for_evaluation();
    const Eigen::Isometry3d T_odom = r.odometry();
    EXPECT_NEAR(T_odom.translation().x(), d, 1e-9);  // odometry believes it arrived
    const double e_dist = T_true.translation().head<2>().norm() - d;
    const double e_yaw = std::atan2(T_true.linear()(1, 0), T_true.linear()(0, 0));
    s_dist += e_dist;
    s_dist2 += e_dist * e_dist;
    s_yaw += e_yaw;
    s_yaw2 += e_yaw * e_yaw;
  }
  const double sd_dist = std::sqrt(s_dist2 / runs - (s_dist / runs) * (s_dist / runs));
  const double sd_yaw = std::sqrt(s_yaw2 / runs - (s_yaw / runs) * (s_yaw / runs));
  // Standard deviations of 200 draws are within 20 % (4 standard errors) of the truth.
  EXPECT_NEAR(sd_dist, 0.02 * d, 0.2 * 0.02 * d);
  EXPECT_NEAR(sd_yaw, M_PI / 180 * d, 0.2 * M_PI / 180 * d);
  EXPECT_LT(std::abs(s_dist / runs), 4 * 0.02 * d / std::sqrt(runs));

  // Without noise, odometry and truth agree.
  SimulatedRobot exact(rc, pioneer(), -2, 0, 0, exact_params());
  exact.follow_segment({d, 1});
  const Eigen::Isometry3d T_true =
      exact.T_world_odom_for_evaluation().inverse() * exact.true_pose_for_evaluation();
  EXPECT_LT((T_true.translation() - exact.odometry().translation()).norm(), 1e-6);
}

// Heading error of the true pose against odometry's, after driving to x = 4 m in `pieces`
// straight segments with noise of 1 degree per metre and nothing else.
double heading_error_after_pieces(const RayCaster& rc, int pieces, bool persistent) {
  SimRobotParams p;
  p.odometry = {0.0, 1.0 * M_PI / 180.0, 0.0, persistent};
  p.seed = 5;
  p.step = 0.05;
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, p);
  for (int i = 1; i <= pieces; ++i) {
    EXPECT_EQ(r.follow_segment({4.0 * i / pieces, 0.0}).reason, robot::StopReason::reached);
  }
  const Eigen::Isometry3d T_true =
      r.T_world_odom_for_evaluation().inverse() * r.true_pose_for_evaluation();
  const Eigen::Matrix3d R = r.odometry().linear().transpose() * T_true.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

TEST(SimulatedRobot, PersistentDriftIsNotResetByStopping) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(
      test::write_world(dir, "flat.sdf", test::aabb_model("ground", -10, -10, -0.2, 10, 10, 0))));
  // A miscalibrated robot drifts the same whether it stops every metre or not...
  const double once = heading_error_after_pieces(rc, 1, true);
  EXPECT_GT(std::abs(once), 1e-4);
  EXPECT_NEAR(heading_error_after_pieces(rc, 4, true), once, 1e-9);
  // ...while per-motion drift draws anew at every start: four pieces do not repeat one's error
  // (heading error std-dev 2 degrees over 4 m once, 1 degree as four independent metres).
  EXPECT_GT(std::abs(heading_error_after_pieces(rc, 4, false) - once), 1e-4);
}

TEST(SimulatedRobot, ARobotOfAnotherShapeDrivesAndScans) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(ramp_world(dir, 10.0 * M_PI / 180.0)));
  SimulatedRobot r(rc, robot::parse_robot_model(test::mast_robot_urdf(), "mast_bot.urdf"), 0, 0, 0,
                   exact_params());
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().z(), 0.0,
              1e-4);  // base_footprint on the ground
  EXPECT_EQ(r.follow_segment({5, 0}).reason, robot::StopReason::reached);
  EXPECT_NEAR(pitch_up(r.true_pose_for_evaluation()), 10.0 * M_PI / 180.0, 1e-4);
  const robot::RobotScan s = r.take_scan({});
  EXPECT_GT(s.scan.points.size(), 1000u);
  EXPECT_NEAR(r.time(), 5.0 / 0.3 + 324.0 / 40.0, 1e-6);  // drive at 0.3 m/s, 324 lines at 40 Hz
}

TEST(SimulatedRobot, ScanIsPosedByOdometryAndTakesTime) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  SimulatedRobot r(rc, pioneer(), 0.5, 0, 0);
  r.follow_segment({0.5, 0.5});
  const robot::RobotScan s = r.take_scan({});
  EXPECT_GT(s.scan.points.size(), 58000u);
  EXPECT_TRUE(s.scan.T_world_sensor.isApprox(r.odometry() * r.model().T_base_sensor()));
  EXPECT_NEAR(s.scan.stamp, r.time(), 1e-12);
  EXPECT_GT(r.time(), 324.0 / 75.0);  // 324 lines at 75 Hz plus the drive
}

// Velocity control (step_velocity): what a ROS base does with cmd_vel, one control period at a
// time.
constexpr double kDt = 1.0 / 75.0;  // one laser line: strata_sim_node's tick

// Steps (v, w) for `seconds`; the first stop, or nullopt.
std::optional<robot::FollowResult> drive_for(SimulatedRobot& r, double v, double w,
                                             double seconds) {
  const int n = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < n; ++i) {
    if (auto stop = r.step_velocity(v, w, kDt)) return stop;
  }
  return std::nullopt;
}

TEST(SimulatedRobotVelocity, StraightRunEndsWhereTheSegmentDoes) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  SimulatedRobot by_segment(rc, pioneer(), -1, 0.5, 0, exact_params());
  SimulatedRobot by_velocity(rc, pioneer(), -1, 0.5, 0, exact_params());
  ASSERT_EQ(by_segment.follow_segment({2, 0}).reason, robot::StopReason::reached);
  EXPECT_FALSE(drive_for(by_velocity, 0.3, 0.0, 2.0 / 0.3));  // 500 steps of 4 mm
  EXPECT_TRUE(
      by_velocity.true_pose_for_evaluation().isApprox(by_segment.true_pose_for_evaluation(), 1e-9));
  EXPECT_TRUE(by_velocity.odometry().isApprox(by_segment.odometry(), 1e-9));
  EXPECT_NEAR(by_velocity.time(), 500 * kDt, 1e-9);
}

TEST(SimulatedRobotVelocity, TurnsAtTheCommandedRateAndClampsToTheLimits) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  EXPECT_FALSE(drive_for(r, 0.0, 0.3, 1.0));  // 0.3 rad
  const Eigen::Matrix3d R = r.odometry().linear();
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), 0.3, 1e-9);
  // 5 m/s and 5 rad/s are clamped to 0.3 m/s and 0.6 rad/s.
  EXPECT_FALSE(r.step_velocity(5.0, 0.0, 1.0));
  EXPECT_NEAR(r.odometry().translation().head<2>().norm(), 0.3, 1e-9);
  EXPECT_FALSE(r.step_velocity(0.0, -5.0, 0.5));
  const Eigen::Matrix3d R2 = r.odometry().linear();
  EXPECT_NEAR(std::atan2(R2(1, 0), R2(0, 0)), 0.0, 1e-9);
  EXPECT_THROW(r.step_velocity(0.1, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(r.step_velocity(NAN, 0.0, kDt), std::invalid_argument);
}

TEST(SimulatedRobotVelocity, AWallStopsItWithACollisionAndItCanBackAway) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(test::write_world(dir, "room.sdf", test::box_room_models())));
  SimulatedRobot r(rc, pioneer(), 0, 0, M_PI / 2, exact_params());  // facing the north wall
  const auto stop = drive_for(r, 0.3, 0.0, 10.0);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->reason, robot::StopReason::collision) << stop->detail;
  EXPECT_NE(stop->detail.find("wall_north"), std::string::npos) << stop->detail;
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().y(), 2.0 - 0.25, 0.06);
  // It stands there: pushing on gets nowhere, backing away works.
  const double y = r.true_pose_for_evaluation().translation().y();
  EXPECT_TRUE(r.step_velocity(0.3, 0.0, kDt));
  EXPECT_EQ(r.true_pose_for_evaluation().translation().y(), y);
  EXPECT_FALSE(drive_for(r, -0.3, 0.0, 1.0));
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().y(), y - 0.3, 1e-6);
}

TEST(SimulatedRobotVelocity, AnAbysmIsAFallAtTheEdge) {
  const RayCaster rc(load_world(pit_world()));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  const auto stop = drive_for(r, 0.3, 0.0, 20.0);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->reason, robot::StopReason::fall) << stop->detail;
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().x(), 3.0 - 0.134, 0.06);
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().z(), 0.11, 1e-4);  // at the edge
}

TEST(SimulatedRobotVelocity, AHighStepIsACollisionALowOneIsClimbed) {
  const RayCaster rc(load_world(steps_world()));
  SimulatedRobot r(rc, pioneer(), 0, 0, 0, exact_params());
  const auto stop = drive_for(r, 0.3, 0.0, 30.0);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->reason, robot::StopReason::collision) << stop->detail;
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().x(), 4.0 - 0.134, 0.06);
  EXPECT_NEAR(r.true_pose_for_evaluation().translation().z(), 0.17, 1e-4);  // on the low step
}

TEST(SimulatedRobotVelocity, DriftIsDrawnOncePerMotionFromAStandstill) {
  const auto dir = test::temp_dir("simrobot");
  const RayCaster rc(load_world(
      test::write_world(dir, "flat.sdf", test::aabb_model("ground", -10, -10, -0.2, 10, 10, 0))));
  SimRobotParams p;  // default noise
  p.seed = 77;
  p.step = 0.3 * kDt;  // the heading drifts per step: equal steps, equal paths
  // The same seed: one motion of 3 m drifts exactly as one segment of 3 m.
  SimulatedRobot by_segment(rc, pioneer(), -2, 0, 0, p);
  SimulatedRobot by_velocity(rc, pioneer(), -2, 0, 0, p);
  ASSERT_EQ(by_segment.follow_segment({3, 0}).reason, robot::StopReason::reached);
  EXPECT_FALSE(drive_for(by_velocity, 0.3, 0.0, 10.0));
  EXPECT_TRUE(
      by_velocity.true_pose_for_evaluation().isApprox(by_segment.true_pose_for_evaluation(), 1e-9));
  EXPECT_GT((by_velocity.true_pose_for_evaluation().translation() -
             by_velocity.T_world_odom_for_evaluation() * by_velocity.odometry().translation())
                .norm(),
            1e-4);  // there is drift
  // Stopping and starting again is a second motion with a drift of its own, as is a second
  // segment.
  by_velocity.step_velocity(0.0, 0.0, kDt);
  EXPECT_FALSE(drive_for(by_velocity, 0.3, 0.0, 10.0));
  ASSERT_EQ(by_segment.follow_segment({6, 0}).reason, robot::StopReason::reached);
  EXPECT_TRUE(
      by_velocity.true_pose_for_evaluation().isApprox(by_segment.true_pose_for_evaluation(), 1e-9));
}

}  // namespace
}  // namespace strata::sim
