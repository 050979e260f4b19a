#pragma once
// Simulator fixtures of the planning tests: small worlds written by the tests, their ground-truth
// MLS maps, and driving the simulated robot along a planned path.

#include <gtest/gtest.h>

#include <cmath>
#include <strata/planning/mls_planner.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/ray_caster.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>
#include <string>
#include <vector>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"

namespace strata::planning::test {

inline robot::RobotModel pioneer() { return robot::load_robot_model(strata::test::pioneer_urdf()); }

/// Noise-free laser and odometry, so that odometry is the truth.
inline sim::SimRobotParams exact_robot() {
  sim::SimRobotParams p;
  p.odometry.translation = 0.0;
  p.odometry.yaw_per_metre = 0.0;
  p.lidar.noise = false;
  return p;
}

/// A ramp of `angle` along +x whose top runs from (x0, z = 0) to height `top`, a slab of 0.2 m,
/// over y in [y0, y1].
inline std::string ramp_model(const std::string& name, double x0, double top, double angle,
                              double y0, double y1) {
  const double len = top / std::sin(angle), t = 0.2;
  const Eigen::Vector3d along(std::cos(angle), 0, std::sin(angle)),
      up(-std::sin(angle), 0, std::cos(angle));
  const Eigen::Vector3d c =
      Eigen::Vector3d(x0, 0.5 * (y0 + y1), 0) + 0.5 * len * along - 0.5 * t * up;
  return strata::test::model_xml(name, strata::test::pose_xml(c.x(), c.y(), c.z(), 0, -angle, 0),
                                 strata::test::box_xml(len, y1 - y0, t));
}

/// How a drive along a path ended.
struct Drive {
  std::vector<robot::FollowResult> segments;
  bool reached = true;
  std::string stop;                 ///< The first stop that was not "reached", with its detail.
  std::vector<Eigen::Vector3d> at;  ///< True base position after each segment (world).
};

/// Places the simulated robot at the path's start (on the surface below `z_from`, heading along
/// the first segment) and hands it the waypoints one by one, as the exploration loop does.
inline Drive drive_path(const sim::RayCaster& world, const std::vector<Eigen::Vector3d>& path,
                        double z_from = NAN) {
  Drive d;
  if (path.size() < 2) return d;
  const double yaw = std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x());
  sim::SimulatedRobot robot(world, pioneer(), path[0].x(), path[0].y(), yaw, exact_robot(), z_from);
  const Eigen::Isometry3d T_odom_world = robot.T_world_odom_for_evaluation().inverse();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d goal = T_odom_world * path[i];
    const robot::FollowResult r = robot.follow_segment(goal.head<2>());
    d.segments.push_back(r);
    d.at.push_back(robot.true_pose_for_evaluation().translation());
    if (r.reason != robot::StopReason::reached) {
      d.reached = false;
      d.stop = std::string(robot::to_string(r.reason)) + " on segment " + std::to_string(i) + ": " +
               r.detail;
      break;
    }
  }
  return d;
}

}  // namespace strata::planning::test
