// The exploration loop on simulated robots in small worlds the tests write: it ends by itself
// with the reachable ground mapped, never falls or collides, stays localized with noisy
// odometry, ends at once where nothing is left to see, and works for a robot of another shape.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <strata/estimation/trajectory_error.hpp>
#include <strata/exploration/coverage.hpp>
#include <strata/exploration/explorer.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::exploration {
namespace {

using strata::test::aabb_model;
using strata::test::two_rooms_models;

/// A robot in a world, with the truth coverage is judged on.
struct Trial {
  sim::RayCaster world;
  robot::RobotModel model;
  sim::SimulatedRobot robot;
  CoverageReference reference;

  Trial(const std::string& world_path, robot::RobotModel m, double x, double y, double yaw,
        const sim::SimRobotParams& rp = {})
      : world(sim::load_world(world_path)),
        model(std::move(m)),
        robot(world, model, x, y, yaw, rp),
        reference(sim::ground_truth_map(world),
                  robot.true_pose_for_evaluation() * Eigen::Vector3d(0, 0, model.ground_z()),
                  coverage_params()) {}

  /// Reachability on the truth judged for this robot's size.
  CoverageParams coverage_params() const {
    CoverageParams cp;
    cp.traversability = params_for(model).planner.traversability;
    return cp;
  }

  ExplorerParams params() const { return params_for(model); }
  double coverage(const Explorer& e) const {
    return reference.coverage(e.pipeline().map(), e.layer(),
                              robot.T_world_odom_for_evaluation().inverse());
  }
  /// Translation APE (RMS) of the scan poses against the truth (world frame), map frame [m].
  double ape(const Explorer& e, const std::vector<Eigen::Isometry3d>& truth_world) const {
    const Eigen::Isometry3d T_map_world = robot.T_world_odom_for_evaluation().inverse();
    std::vector<Eigen::Isometry3d> truth;
    for (const Eigen::Isometry3d& T : truth_world) truth.push_back(T_map_world * T);
    return estimation::trajectory_error(e.pipeline().trajectory(), truth).ape.rmse;
  }
};

std::string world_path(const std::string& name, const std::string& models) {
  return strata::test::write_world(strata::test::temp_dir(name), name + ".sdf", models);
}

TEST(Explorer, ExploresTwoRoomsByItselfWithNoisyOdometryAndStaysLocalized) {
  Trial t(world_path("explore_two_rooms", two_rooms_models()),
          robot::load_robot_model(strata::test::pioneer_urdf()), -1.0, 0.0, 0.0);
  Explorer explorer(t.robot, t.params());
  std::vector<Eigen::Isometry3d> truth;
  int decisions = 0;
  explorer.on_scan = [&](const ScanEvent&) { truth.push_back(t.robot.true_pose_for_evaluation()); };
  // No roundabout drives: a path taken is at most 1.5 times the Dijkstra's patch path plus
  // 2 m of slack and the robot's length (a plan may start up to that far ahead).
  double worst_detour = 0.0;
  explorer.on_decision = [&](const DecisionEvent& e) {
    ++decisions;
    if (e.plan.status != planning::PlanStatus::exact || e.plan.waypoints.empty()) return;
    const mapping::MlsMap& map = explorer.pipeline().map();
    std::vector<Eigen::Vector3d> along{e.plan.waypoints.front()};
    for (const mapping::PatchRef& ref : e.decision_data->path) {
      const Eigen::Vector2d xy = map.cell_center(ref.cell);
      along.emplace_back(xy.x(), xy.y(), map.patches(ref.cell)[ref.index].mean);
    }
    along.push_back(e.viewpoint);
    double patch_path = 0.0;
    for (std::size_t i = 1; i < along.size(); ++i) patch_path += (along[i] - along[i - 1]).norm();
    worst_detour = std::max(worst_detour, e.plan.length - (1.5 * patch_path + 2.0 + 0.55));
  };
  const ExplorationResult r = explorer.run();

  EXPECT_LE(worst_detour, 0.0) << "a planned path was longer than the detour bound by this [m]";
  EXPECT_EQ(r.terminated_reason, "no candidates") << r.detail;
  EXPECT_EQ(r.falls, 0);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(t.coverage(explorer), 0.95);
  EXPECT_GE(r.viewpoints, 1);
  EXPECT_EQ(r.scans, static_cast<int>(truth.size()));
  EXPECT_EQ(r.decisions, decisions);
  EXPECT_GT(r.distance, 3.0);  // it went through the door into the east room
  EXPECT_LT(t.ape(explorer, truth), 0.1);
  // Between its 3D scans it localized from laser lines, and MCL's estimates were taken.
  EXPECT_GT(r.localizations_applied, 0);
  EXPECT_LE(r.localizations_applied, r.localizations);
  // The east room is in the map: patches beyond the divider.
  bool east = false;
  explorer.pipeline().map().for_each_cell([&](mapping::CellIndex c, mapping::PatchRange) {
    const Eigen::Vector3d p = t.robot.T_world_odom_for_evaluation() *
                              Eigen::Vector3d(explorer.pipeline().map().cell_center(c).x(),
                                              explorer.pipeline().map().cell_center(c).y(), 0.0);
    if (p.x() > 5.5) east = true;
  });
  EXPECT_TRUE(east);
}

// A miscalibrated base: 2 % of distance and 2 degrees of heading per metre, the same on every
// motion (sim.robot.odometry.persistent), so that stopping every half metre to localize does not
// average it out. The estimate stays within 0.1 m where odometry alone ends far off.
TEST(Explorer, StaysLocalizedWhenOdometryDriftsTheSameWayAllRun) {
  sim::SimRobotParams rp;
  rp.odometry = {0.02, 2.0 * M_PI / 180.0, 0.0, true};
  rp.seed = 3;
  Trial t(world_path("explore_persistent", two_rooms_models()),
          robot::load_robot_model(strata::test::pioneer_urdf()), -1.0, 0.0, 0.0, rp);
  Explorer explorer(t.robot, t.params());
  std::vector<Eigen::Isometry3d> truth, odometry;
  explorer.on_scan = [&](const ScanEvent&) {
    truth.push_back(t.robot.true_pose_for_evaluation());
    odometry.push_back(t.robot.T_world_odom_for_evaluation() * t.robot.odometry());
  };
  const ExplorationResult r = explorer.run();
  EXPECT_EQ(r.terminated_reason, "no candidates") << r.detail;
  EXPECT_EQ(r.falls, 0);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(t.coverage(explorer), 0.95);
  EXPECT_LT(t.ape(explorer, truth), 0.1);
  ASSERT_FALSE(truth.empty());
  const double odometry_off = (odometry.back().translation() - truth.back().translation()).norm();
  EXPECT_GT(odometry_off, 0.2) << "the drift this test is about did not show";
}

TEST(Explorer, GoesWithoutTheClearanceWhereTheClearanceLeavesNoWay) {
  // The footprint with its clearance (0.49 + 2 x 0.4 m) does not fit through the 1.2 m door;
  // the bare one does, and the east room gets explored through it.
  Trial t(world_path("explore_clearance", two_rooms_models()),
          robot::load_robot_model(strata::test::pioneer_urdf()), -1.0, 0.0, 0.0);
  ExplorerParams p = t.params();
  p.planner.footprint.clearance = 0.4;
  Explorer explorer(t.robot, p);
  int without = 0;
  explorer.on_decision = [&](const DecisionEvent& e) {
    without += e.plan.message.find("without clearance") != std::string::npos;
  };
  const ExplorationResult r = explorer.run();
  EXPECT_EQ(r.terminated_reason, "no candidates") << r.detail;
  EXPECT_EQ(r.falls + r.collisions, 0);
  EXPECT_GE(without, 1);
  double east = -1e9;  // the easternmost mapped cell, world frame [m]
  explorer.pipeline().map().for_each_cell([&](mapping::CellIndex c, mapping::PatchRange) {
    const Eigen::Vector2d xy = explorer.pipeline().map().cell_center(c);
    east = std::max(
        east, (t.robot.T_world_odom_for_evaluation() * Eigen::Vector3d(xy.x(), xy.y(), 0.0)).x());
  });
  EXPECT_GT(east, 5.5);
  EXPECT_GE(t.coverage(explorer), 0.9);
}

TEST(Explorer, EndsAtOnceWhereNothingIsLeftToSee) {
  // A closed 2.4 x 2.4 m room: the first scan sees all of it.
  const std::string models = aabb_model("floor", -1.4, -1.4, -0.2, 1.4, 1.4, 0.0) +
                             aabb_model("w_e", 1.2, -1.4, 0.0, 1.4, 1.4, 2.5) +
                             aabb_model("w_w", -1.4, -1.4, 0.0, -1.2, 1.4, 2.5) +
                             aabb_model("w_n", -1.2, 1.2, 0.0, 1.2, 1.4, 2.5) +
                             aabb_model("w_s", -1.2, -1.4, 0.0, 1.2, -1.2, 2.5);
  Trial t(world_path("explore_closet", models),
          robot::load_robot_model(strata::test::pioneer_urdf()), 0.0, 0.0, 0.0);
  Explorer explorer(t.robot, t.params());
  const ExplorationResult r = explorer.run();
  EXPECT_EQ(r.terminated_reason, "no candidates");
  // The first scan leaves at most one frontier the robot turns to see (the floor behind the
  // laser's blind corners); then nothing.
  EXPECT_LE(r.scans, 2);
  EXPECT_LE(r.decisions, 2);
  EXPECT_LT(r.distance, 1.5);
  // An Explorer explores once (a second run would begin from this one's map and pose).
  EXPECT_THROW(explorer.run(), std::logic_error);
}

TEST(Explorer, ARobotOfAnotherShapeExploresToTheEnd) {
  const auto dir = strata::test::temp_dir("explore_mast");
  const std::string urdf = (dir / "mast.urdf").string();
  std::ofstream(urdf) << strata::test::mast_robot_urdf();
  sim::SimRobotParams rp;
  rp.odometry = {0.0, 0.0, 0.0};
  // Its 0.8 x 0.6 m body turns in a circle of 1 m: a door of 1.6 m.
  Trial t(world_path("explore_mast_rooms", two_rooms_models(1.6)), robot::load_robot_model(urdf),
          -1.0, 0.0, 0.0, rp);
  ExplorerParams p = t.params();
  EXPECT_NEAR(p.planner.footprint.length, 0.8, 1e-6);
  EXPECT_NEAR(p.planner.footprint.width, 0.6, 1e-6);
  EXPECT_NEAR(p.pipeline.traversability.robot_radius, 0.3, 1e-6);
  Explorer explorer(t.robot, p);
  const ExplorationResult r = explorer.run();
  EXPECT_EQ(r.terminated_reason, "no candidates") << r.detail;
  EXPECT_EQ(r.falls + r.collisions, 0);
  EXPECT_GE(t.coverage(explorer), 0.9);
}

/// A simulated robot whose drive gives out after `working` segments: it then reports every
/// segment driven to its end but stays where it is, so that each scan on the way is taken at
/// the same place, as a replanned route that leads back where the robot was makes it.
class StallingRobot final : public robot::Robot {
 public:
  StallingRobot(sim::SimulatedRobot& robot, int working) : robot_(robot), working_(working) {}
  const robot::RobotModel& model() const override { return robot_.model(); }
  Eigen::Isometry3d odometry() const override { return robot_.odometry(); }
  double time() const override { return robot_.time(); }
  robot::RobotScan take_scan(const data::TiltScanPattern& pattern) override {
    return robot_.take_scan(pattern);
  }
  robot::FollowResult follow_segment(const Eigen::Vector2d& goal_odom,
                                     robot::Direction direction) override {
    if (working_-- > 0) return robot_.follow_segment(goal_odom, direction);
    robot::FollowResult f;
    f.distance = (goal_odom - robot_.odometry().translation().head<2>()).norm();
    f.progress = 1.0;
    f.T_odom_base = robot_.odometry();
    return f;
  }

 private:
  sim::SimulatedRobot& robot_;
  int working_;
};

TEST(Explorer, GivesUpAViewpointTheWayToWhichDoesNotGetShorter) {
  Trial t(world_path("explore_stall", two_rooms_models()),
          robot::load_robot_model(strata::test::pioneer_urdf()), -1.0, 0.0, 0.0);
  StallingRobot robot(t.robot, 2);
  ExplorerParams p = t.params();
  p.loop.max_scans = 12;
  Explorer explorer(robot, p);
  std::vector<Eigen::Vector3d> chosen;
  explorer.on_decision = [&](const DecisionEvent& e) {
    if (e.plan.status == planning::PlanStatus::exact) chosen.push_back(e.viewpoint);
  };
  const ExplorationResult r = explorer.run();
  // Every viewpoint is given up two scans after the way to it stopped getting shorter, and the
  // next one chosen is another (a given-up viewpoint keeps candidates within
  // loop.failed_radius out); without the rule the robot scans in place to max_scans.
  EXPECT_EQ(r.terminated_reason, "max scans");
  EXPECT_GE(r.stalled_goals, 3);
  EXPECT_GE(r.decisions, r.stalled_goals);
  ASSERT_GE(chosen.size(), 2u);
  for (std::size_t i = 1; i < chosen.size(); ++i) {
    EXPECT_GT((chosen[i] - chosen[i - 1]).head<2>().norm(), p.loop.failed_radius - 1e-6);
  }
  // At most loop.max_stalls + 1 scans per viewpoint on the way: two that made no progress.
  EXPECT_LE(r.scans, 1 + (p.loop.max_stalls + 1) * r.decisions);

  // With the rule off (max_stalls 0) the robot scans in place on the way to the first one.
  p.loop.max_stalls = 0;
  StallingRobot stuck(t.robot, 2);
  const ExplorationResult off = Explorer(stuck, p).run();
  EXPECT_EQ(off.terminated_reason, "max scans");
  EXPECT_EQ(off.stalled_goals, 0);
  EXPECT_LE(off.decisions, 2);
}

TEST(Explorer, RejectsInvalidParameters) {
  Trial t(world_path("explore_params", two_rooms_models()),
          robot::load_robot_model(strata::test::pioneer_urdf()), -1.0, 0.0, 0.0);
  ExplorerParams p = t.params();
  p.loop.max_scans = 0;
  try {
    Explorer e(t.robot, p);
    FAIL() << "max_scans 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loop.max_scans"), std::string::npos) << e.what();
  }
  // The loop holds one traversability (the pipeline's) and one step cost (the planner's): a
  // second copy set apart would be ignored.
  ExplorerParams apart = t.params();
  EXPECT_EQ(validate(apart), "");
  apart.planner.traversability.max_step = 0.2;
  EXPECT_NE(validate(apart).find("planner.traversability differs from pipeline.traversability"),
            std::string::npos);
  apart = t.params();
  apart.exploration.travel.cost.penalty_weight = 3.0;
  EXPECT_NE(validate(apart).find("exploration.travel.cost differs from planner.cost"),
            std::string::npos);
}

// The ground the loop enters under the robot is what it stands on: a disc of the half diagonal
// entered up to 0.2 m of ground beside it, over a drop too, and on the campus each stop at the
// world's edge moved the map's edge out until the robot fell off it after 670 scans.
TEST(Explorer, TheGroundEnteredUnderTheRobotIsItsFootprint) {
  const robot::RobotModel model = robot::load_robot_model(strata::test::pioneer_urdf());
  const planning::Footprint f = footprint_of(model);
  const double res = 0.1, hl = 0.5 * f.length, hw = 0.5 * f.width;
  const std::vector<Eigen::Vector3f> points = ground_under_footprint(model, f, res);
  ASSERT_FALSE(points.empty());
  std::vector<Eigen::Vector3d> base;
  for (const Eigen::Vector3f& p : points) {
    base.push_back(model.T_base_sensor() * p.cast<double>());
    EXPECT_LE(std::abs(base.back().x()), hl + 1e-6);
    EXPECT_LE(std::abs(base.back().y()), hw + 1e-6);
    EXPECT_NEAR(base.back().z(), model.ground_z(), 1e-5);
  }
  // Every cell wholly under the footprint gets a point, wherever the map's grid lies.
  for (const double shift : {0.0, 0.031, 0.077}) {
    for (double cx = -hl; cx + res <= hl; cx += 0.5 * res) {
      for (double cy = -hw; cy + res <= hw; cy += 0.5 * res) {
        const double x0 = std::floor((cx + shift) / res) * res - shift;  // the cell's corner
        const double y0 = std::floor((cy + shift) / res) * res - shift;
        if (x0 < -hl || y0 < -hw || x0 + res > hl || y0 + res > hw) continue;
        const bool hit = std::any_of(base.begin(), base.end(), [&](const Eigen::Vector3d& b) {
          return b.x() >= x0 && b.x() < x0 + res && b.y() >= y0 && b.y() < y0 + res;
        });
        EXPECT_TRUE(hit) << "cell at " << x0 << ", " << y0 << " (grid shifted " << shift << ")";
      }
    }
  }
  // Around the footprint, out to the half diagonal plus a cell, only over ground the map has:
  // here a floor at the base's ground height over x < 0 and nothing beyond.
  const std::vector<Eigen::Vector3f> rim = ground_around_footprint(model, f, res);
  ASSERT_FALSE(rim.empty());
  for (const Eigen::Vector3f& p : rim) {
    const Eigen::Vector3d b = model.T_base_sensor() * p.cast<double>();
    EXPECT_TRUE(std::abs(b.x()) > hl || std::abs(b.y()) > hw);
    EXPECT_LE(b.head<2>().norm(), std::hypot(hl, hw) + res + 1e-6);
  }
  mapping::MlsMap map;
  for (int ix = -10; ix < 0; ++ix) {
    for (int iy = -10; iy < 10; ++iy) {
      mapping::Patch floor;
      floor.mean = static_cast<float>(model.ground_z());
      floor.variance = 1e-4f;
      map.set_patches({ix, iy}, &floor, 1);
    }
  }
  const Eigen::Isometry3d T_map_sensor = model.T_base_sensor();  // the base at the map's origin
  const std::vector<Eigen::Vector3f> kept = over_mapped_ground(map, T_map_sensor, rim, 0.1);
  EXPECT_GT(kept.size(), 0u);
  EXPECT_LT(kept.size(), rim.size());
  for (const Eigen::Vector3f& p : kept) EXPECT_LT((T_map_sensor * p.cast<double>()).x(), 0.0);
  // Ground 0.3 m lower is another surface, not this ground.
  EXPECT_TRUE(
      over_mapped_ground(map, Eigen::Translation3d(0, 0, 0.3) * T_map_sensor, rim, 0.1).empty());
}

TEST(Coverage, TheTruthCoversItselfAndAnEmptyMapNothing) {
  const auto path = world_path("coverage_self", two_rooms_models());
  const sim::RayCaster world(sim::load_world(path));
  const mapping::MlsMap truth = sim::ground_truth_map(world);
  const CoverageReference reference(truth, Eigen::Vector3d(-1.0, 0.0, 0.0));
  // Both rooms are reachable through the door: about 9.4 x 4 m of floor, minus the strips
  // along the walls that the robot's radius keeps it from.
  EXPECT_GT(reference.size(), 2500u);
  EXPECT_LT(reference.size(), 3800u);
  ExplorationLayer layer;
  layer.recompute(truth);
  EXPECT_GE(reference.coverage(truth, layer, Eigen::Isometry3d::Identity()), 0.95);
  const MapError self = reference.map_error(truth, Eigen::Isometry3d::Identity());
  EXPECT_EQ(self.rmse, 0.0);
  EXPECT_EQ(self.unmatched, 0u);
  EXPECT_GT(self.matched, reference.size());
  // Lifted by 0.2 m, no patch is within the 0.1 m tolerance, and the height error is 0.2 m.
  Eigen::Isometry3d lifted = Eigen::Isometry3d::Identity();
  lifted.translation().z() = 0.2;
  EXPECT_EQ(reference.coverage(truth, layer, lifted.inverse()), 0.0);
  EXPECT_NEAR(reference.map_error(truth, lifted.inverse()).rmse, 0.2, 1e-4);
  const mapping::MlsMap empty;
  EXPECT_EQ(reference.coverage(empty, ExplorationLayer(), Eigen::Isometry3d::Identity()), 0.0);
}

TEST(Coverage, StartOffTheGroundTruthIsAnError) {
  const auto path = world_path("coverage_off", two_rooms_models());
  const sim::RayCaster world(sim::load_world(path));
  EXPECT_THROW(CoverageReference(sim::ground_truth_map(world), Eigen::Vector3d(50.0, 50.0, 0.0)),
               std::invalid_argument);
  // On the floor but 5 cm from the west wall, closer than the robot's radius: no drive starts
  // there, and from it only the start itself would count as reachable.
  try {
    CoverageReference(sim::ground_truth_map(world), Eigen::Vector3d(-2.45, 0.0, 0.0));
    FAIL() << "a start beside the wall was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not on traversable ground"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace strata::exploration
