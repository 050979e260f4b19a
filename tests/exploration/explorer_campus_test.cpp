// The exploration loop on the shipped campus world, one site at a time (ExplorationParams::region,
// so that CI runs stay short): around the bridge it maps the road under the deck, around the
// abysm it never drives in. The whole campus is in bench/explore_compare.sh.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <strata/exploration/explorer.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>
#include <string>

#include "robot/robot_fixtures.hpp"

namespace strata::exploration {
namespace {

struct Site {
  double x_min, y_min, x_max, y_max;  // world frame [m]
  double start_x, start_y;            // heading east, so the map's axes are the world's
};

struct SiteRun {
  ExplorationResult result;
  mapping::MlsMap map;            // the built map, world frame by T_world_map
  Eigen::Isometry3d T_world_map;  // the simulator's truth of where the map frame lies
  std::vector<Eigen::Vector3d> trajectory_world;
};

const sim::RayCaster& campus() {
  static const sim::RayCaster world(sim::load_world(strata::test::world_file("campus.sdf")));
  return world;
}

// With `explore_seed`, as `strata explore --seed N` runs (explore_defaults, that seed for the
// simulator, the candidates and the planner); without, the library's defaults.
SiteRun explore_site(const Site& s, int max_scans, std::optional<std::uint64_t> explore_seed = {}) {
  const robot::RobotModel model = robot::load_robot_model(strata::test::pioneer_urdf());
  sim::SimRobotParams sp;
  ExplorerParams p = params_for(model);
  if (explore_seed) {
    p = explore_defaults(model);
    sp.seed = sp.lidar.seed = *explore_seed;
    p.exploration.candidates.seed = *explore_seed;
    p.planner.seed = static_cast<std::uint32_t>(*explore_seed);
  }
  sim::SimulatedRobot robot(campus(), model, s.start_x, s.start_y, 0.0, sp);
  p.exploration.candidates.samples = 20;  // CI's coarser configuration
  p.loop.max_scans = max_scans;
  // The odometry frame starts at the robot's pose, heading east: the site shifted by the start.
  const Eigen::Vector3d o = robot.T_world_odom_for_evaluation().translation();
  p.exploration.region = {s.x_min - o.x(), s.y_min - o.y(), s.x_max - o.x(), s.y_max - o.y()};
  Explorer explorer(robot, p);
  SiteRun out;
  out.result = explorer.run();
  out.map = explorer.pipeline().map();
  out.T_world_map = robot.T_world_odom_for_evaluation();
  for (const Eigen::Vector3d& q : out.result.odometry_path)
    out.trajectory_world.push_back(out.T_world_map * q);
  return out;
}

// The lowest horizontal patch top of the truth at (x, y) [m].
double lowest_top(const mapping::MlsMap& truth, double x, double y) {
  double z = INFINITY;
  for (const mapping::Patch& q : truth.patches(truth.cell_at(x, y)))
    if (!q.is_vertical()) z = std::min(z, static_cast<double>(q.mean));
  return z;
}

// Share of the truth's cells in the world box [x0, x1] x [y0, y1] where the truth has a
// horizontal patch within 0.15 m of `z` (world) and the built map has one within 0.1 m of it.
double mapped_share(const SiteRun& run, const mapping::MlsMap& truth, double x0, double y0,
                    double x1, double y1, double z) {
  const double res = truth.resolution();
  int cells = 0, mapped = 0;
  for (double x = x0 + 0.5 * res; x < x1; x += res) {
    for (double y = y0 + 0.5 * res; y < y1; y += res) {
      std::optional<float> want;
      for (const mapping::Patch& q : truth.patches(truth.cell_at(x, y))) {
        if (!q.is_vertical() && std::abs(q.mean - z) < 0.15f) want = q.mean;
      }
      if (!want) continue;
      ++cells;
      const Eigen::Vector3d m = run.T_world_map.inverse() * Eigen::Vector3d(x, y, *want);
      for (const mapping::Patch& q : run.map.patches(run.map.cell_at(m.x(), m.y()))) {
        if (std::abs(q.mean - m.z()) <= 0.1f) {
          ++mapped;
          break;
        }
      }
    }
  }
  return cells == 0 ? 0.0 : static_cast<double>(mapped) / cells;
}

// Share of the cells of the world box [x0, x1] x [y0, y1] where the built map holds a patch top
// within 0.1 m of `z` (world).
double top_share(const SiteRun& run, double res, double x0, double y0, double x1, double y1,
                 double z) {
  int cells = 0, mapped = 0;
  for (double x = x0 + 0.5 * res; x < x1; x += res) {
    for (double y = y0 + 0.5 * res; y < y1; y += res) {
      ++cells;
      const Eigen::Vector3d m = run.T_world_map.inverse() * Eigen::Vector3d(x, y, z);
      for (const mapping::Patch& q : run.map.patches(run.map.cell_at(m.x(), m.y()))) {
        if (std::abs(q.mean - m.z()) <= 0.1f) {
          ++mapped;
          break;
        }
      }
    }
  }
  return static_cast<double>(mapped) / cells;
}

TEST(ExplorerCampus, MapsTheRoadUnderTheBridgeAndTheDeck) {
  // The bridge runs along y at x = -15 (deck 1.5 m high over y in [8, 16], ramps down to the
  // ground at y = 2 and y = 22); the road passes under it along x between the abutments, y in
  // [10, 14]. From the road only the deck's and the ramps' undersides are seen; the part of a
  // ramp seen from its foot is where the frontier leads up (mapping::top_unknown). Three seeds
  // of explore's configuration; each must map both levels.
  const mapping::MlsMap truth = sim::ground_truth_map(campus());
  const double road = lowest_top(truth, -15.0, 12.0);
  ASSERT_LT(road, 0.3);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const SiteRun run = explore_site({-19.0, 2.0, -11.0, 21.0, -12.0, 3.0}, 250, seed);
    const std::string why = "seed " + std::to_string(seed) + ": " + run.result.detail;
    EXPECT_EQ(run.result.terminated_reason, "no candidates") << why;
    EXPECT_EQ(run.result.falls, 0) << why;
    EXPECT_EQ(run.result.collisions, 0) << why;
    EXPECT_GE(mapped_share(run, truth, -16.0, 10.5, -14.0, 13.5, road), 0.8)
        << "road under the deck, " << why;
    EXPECT_GE(top_share(run, truth.resolution(), -16.0, 8.5, -14.0, 15.5, 1.5), 0.9)
        << "deck, " << why;
  }
}

TEST(ExplorerCampus, NeverDrivesIntoTheAbysm) {
  // The abysm: x in [10, 16], y in [-16, -10] with 0.2 m thick walls, 2 m deep. 30 scans take
  // the robot round it from the north-west corner.
  const SiteRun run = explore_site({8.0, -18.0, 18.0, -8.0, 8.5, -8.5}, 30);
  EXPECT_EQ(run.result.falls, 0) << run.result.detail;
  EXPECT_EQ(run.result.collisions, 0) << run.result.detail;
  for (const Eigen::Vector3d& q : run.trajectory_world) {
    EXPECT_FALSE(q.x() > 10.2 && q.x() < 15.8 && q.y() > -15.8 && q.y() < -10.2)
        << "over the abysm at " << q.transpose();
    EXPECT_GT(q.z(), -0.5) << "in the abysm at " << q.transpose();
  }
  // It went round: the ground on both sides of the pit is mapped.
  const mapping::MlsMap truth = sim::ground_truth_map(campus());
  const double ground = lowest_top(truth, 13.0, -8.0);
  EXPECT_GE(mapped_share(run, truth, 11.0, -9.5, 15.0, -8.0, ground), 0.8) << "north rim";
  const double far = lowest_top(truth, 13.0, -17.5);
  EXPECT_GE(mapped_share(run, truth, 11.0, -18.0, 15.0, -16.5, far), 0.8) << "south rim";
}

}  // namespace
}  // namespace strata::exploration
