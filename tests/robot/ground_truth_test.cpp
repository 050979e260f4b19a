#include <gtest/gtest.h>

#include <strata/mapping/insert_scan.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::sim {
namespace {

std::vector<mapping::Patch> patches_at(const mapping::MlsMap& m, double x, double y) {
  const mapping::PatchRange r = m.patches(m.cell_at(x, y));
  return std::vector<mapping::Patch>(r.begin(), r.end());
}

TEST(GroundTruth, BridgeHasGroundAndDeckUnderIt) {
  const auto dir = test::temp_dir("truth");
  // Ground, a deck 0.2 m thick with its top at 1.5 m over x in [-2, 2], a wall and a table.
  const std::string models = test::aabb_model("ground", -6, -6, -0.2, 6, 6, 0) +
                             test::aabb_model("deck", -2, -1.5, 1.3, 2, 1.5, 1.5) +
                             test::aabb_model("wall", 4.0, -3, 0, 4.2, 3, 2.5);
  GroundTruthParams p;
  p.region = Eigen::AlignedBox2d(Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5));
  const mapping::MlsMap m =
      ground_truth_map(RayCaster(load_world(test::write_world(dir, "bridge.sdf", models))), p);
  for (double x : {-1.55, 0.05, 1.45}) {
    const auto under = patches_at(m, x, 0.35);
    ASSERT_EQ(under.size(), 2u) << "x " << x;
    EXPECT_NEAR(under[0].mean, 0.0, 1e-4);
    EXPECT_FALSE(under[0].is_vertical());
    EXPECT_NEAR(under[1].mean, 1.5, 1e-4);
    EXPECT_FALSE(under[1].is_vertical());
  }
  const auto open = patches_at(m, -3.05, 0.35);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_NEAR(open[0].mean, 0.0, 1e-4);
  // The wall cells hold one vertical patch from the floor to the wall top.
  const auto wall = patches_at(m, 4.05, 0.35);
  ASSERT_EQ(wall.size(), 1u);
  EXPECT_TRUE(wall[0].is_vertical());
  EXPECT_NEAR(wall[0].mean, 2.5, 1e-4);
  EXPECT_NEAR(wall[0].depth, 2.5, 1e-4);
  // Every cell of the region has at least the ground.
  EXPECT_GE(m.patch_count(), 100u * 100u);
}

// `sim truth --resolution 0.001` on the campus (3.6e9 cells) ran for hours.
TEST(GroundTruth, ARegionOfTooManyCellsIsAnError) {
  const auto dir = test::temp_dir("truth_cells");
  const RayCaster world(load_world(
      test::write_world(dir, "floor.sdf", test::aabb_model("ground", -30, -30, -0.2, 30, 30, 0))));
  GroundTruthParams p;
  p.map.resolution = 0.001;
  try {
    ground_truth_map(world, p);
    FAIL() << "3.6e9 cells were accepted";
  } catch (const std::invalid_argument& e) {
    test::expect_one_line_with(e.what(), "the region 60 x 60 m at 0.001 m is 3.6");
  }
}

TEST(GroundTruth, CampusBridgeAbysmAndIndoorTable) {
  GroundTruthParams p;
  p.region = Eigen::AlignedBox2d(Eigen::Vector2d(-17, 9), Eigen::Vector2d(-13, 15));
  const RayCaster campus(load_world(test::world_file("campus.sdf")));
  const mapping::MlsMap bridge = ground_truth_map(campus, p);
  const auto under = patches_at(bridge, -15.05, 12.05);  // the passage under the deck
  ASSERT_EQ(under.size(), 2u);
  EXPECT_NEAR(under[0].mean, 0.0, 1e-3);
  EXPECT_NEAR(under[1].mean, 1.5, 1e-3);

  p.region = Eigen::AlignedBox2d(Eigen::Vector2d(9, -14), Eigen::Vector2d(14, -12));
  const mapping::MlsMap pit = ground_truth_map(campus, p);
  const auto inside = patches_at(pit, 13.05, -13.05);
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_NEAR(inside[0].mean, -2.0, 1e-3);
  const auto edge = patches_at(pit, 10.15, -13.05);  // the pit's west wall
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_TRUE(edge[0].is_vertical());
  EXPECT_NEAR(edge[0].mean, 0.0, 1e-3);
  EXPECT_NEAR(edge[0].depth, 2.0, 1e-3);

  p.region = Eigen::AlignedBox2d(Eigen::Vector2d(-3, 1.8), Eigen::Vector2d(-2, 2.2));
  const mapping::MlsMap table =
      ground_truth_map(RayCaster(load_world(test::world_file("indoor.sdf"))), p);
  const auto t = patches_at(table, -2.45, 2.05);
  ASSERT_EQ(t.size(), 2u);  // floor and table top
  EXPECT_NEAR(t[0].mean, 0.0, 1e-4);
  EXPECT_NEAR(t[1].mean, 0.76, 1e-4);
}

TEST(GroundTruth, MlsOfASimulatedIndoorScanHasVerticalPatchesAtTheWalls) {
  const RayCaster indoor(load_world(test::world_file("indoor.sdf")));
  const robot::RobotModel m = robot::load_robot_model(test::pioneer_urdf());
  SimulatedRobot r(indoor, m, 0, 0, 0);
  robot::RobotScan s = r.take_scan({});
  s.scan.T_world_sensor = r.true_pose_for_evaluation() * s.T_base_sensor;  // world frame
  mapping::MlsMap map;
  mapping::InsertParams ip;
  ip.min_range = m.laser().min_range;
  ip.max_range = m.laser().max_range;
  mapping::insert_scan(map, s.scan, ip);
  // The foyer's north wall (face at y = 3.9) and west wall (face at x = -4.9), seen from the
  // origin: every cell column along them holds a vertical patch taller than any furniture there
  // (the table and bench shadow parts of the walls, so not all of the 2.5 m are seen).
  auto tallest_vertical = [&](double x, double y) {
    float best = 0.0f;
    for (const mapping::Patch& p : patches_at(map, x, y)) {
      if (p.is_vertical()) best = std::max(best, p.depth);
    }
    return best;
  };
  for (double x = -4.45; x < 0.0; x += 0.5) {
    EXPECT_GT(std::max(tallest_vertical(x, 3.85), tallest_vertical(x, 3.95)), 1.0f) << "x " << x;
  }
  for (double y = -3.45; y < 3.5; y += 0.5) {
    EXPECT_GT(std::max(tallest_vertical(-4.85, y), tallest_vertical(-4.95, y)), 1.0f) << "y " << y;
  }
  // The open floor of the foyer is horizontal.
  const auto floor = patches_at(map, -1.05, -1.05);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_FALSE(floor[0].is_vertical());
  EXPECT_NEAR(floor[0].mean, 0.0, 0.03);
}

}  // namespace
}  // namespace strata::sim
