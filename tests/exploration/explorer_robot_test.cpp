// What the exploration loop does when the robot misbehaves: a robot that stops answering ends
// the run with what was explored until then, and the robot's own time (a laser's sweep, the
// simulator's ray casting) is not counted as the loop's compute.

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <strata/exploration/explorer.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>
#include <string>
#include <thread>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::exploration {
namespace {

/// A robot in front of another: 3D scans (more than one pan angle) can be made to throw after a
/// number of them, or to take longer; laser lines and driving pass through.
class WrappedRobot final : public robot::Robot {
 public:
  explicit WrappedRobot(robot::Robot& inner) : inner_(inner) {}
  int scans_before_failure = -1;  ///< -1: never fails.
  double seconds_per_scan = 0.0;  ///< Extra time each 3D scan takes.
  int scans = 0;

  const robot::RobotModel& model() const override { return inner_.model(); }
  Eigen::Isometry3d odometry() const override { return inner_.odometry(); }
  double time() const override { return inner_.time(); }
  robot::RobotScan take_scan(const data::TiltScanPattern& pattern) override {
    if (pattern.pan_count > 1) {
      if (scans_before_failure >= 0 && scans >= scans_before_failure)
        throw std::runtime_error("the laser driver stopped answering");
      ++scans;
      std::this_thread::sleep_for(std::chrono::duration<double>(seconds_per_scan));
    }
    return inner_.take_scan(pattern);
  }
  robot::FollowResult follow_segment(const Eigen::Vector2d& goal_odom,
                                     robot::Direction direction) override {
    return inner_.follow_segment(goal_odom, direction);
  }

 private:
  robot::Robot& inner_;
};

struct TwoRooms {
  sim::RayCaster world{
      sim::load_world(strata::test::write_world(strata::test::temp_dir("explore_robot_errors"),
                                                "rooms.sdf", strata::test::two_rooms_models()))};
  robot::RobotModel model = robot::load_robot_model(strata::test::pioneer_urdf());
  sim::SimulatedRobot sim{world, model, -1.0, 0.0, 0.0};
  WrappedRobot robot{sim};
};

TEST(ExplorerRobot, ARobotThatStopsAnsweringEndsTheRunWithWhatWasExplored) {
  TwoRooms t;
  t.robot.scans_before_failure = 3;  // the two rooms take more (see explorer_test.cpp)
  Explorer explorer(t.robot, params_for(t.model));
  const ExplorationResult r = explorer.run();
  EXPECT_EQ(r.terminated_reason, "robot error");
  EXPECT_NE(r.detail.find("the laser driver stopped answering"), std::string::npos) << r.detail;
  EXPECT_EQ(r.scans, 3);
  EXPECT_EQ(explorer.pipeline().trajectory().size(), 3u);
  EXPECT_GE(r.decisions, 1);
  EXPECT_GT(r.distance, 0.5);  // it drove between its scans, and that is kept
  EXPECT_EQ(r.falls + r.collisions, 0);
}

TEST(ExplorerRobot, TheRobotsScanTimeIsNotTheLoopsCompute) {
  TwoRooms t;
  t.robot.seconds_per_scan = 1.5;
  ExplorerParams p = params_for(t.model);
  p.loop.max_scans = 2;
  Explorer explorer(t.robot, p);
  const auto t0 = std::chrono::steady_clock::now();
  const ExplorationResult r = explorer.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.scans, 2);
  EXPECT_GT(r.compute_seconds, 0.0);
  // Both 3D scans' 1.5 s passed outside the compute the loop counts.
  EXPECT_GE(wall - r.compute_seconds, 2 * t.robot.seconds_per_scan)
      << "compute " << r.compute_seconds << " s of " << wall << " s";
}

}  // namespace
}  // namespace strata::exploration
