// DESIGN.md 3, "judged by its top", on the simulator's ground truth of small worlds: a ramp that
// lands on a deck over a wall is drivable end to end, a deck with open edges is entered only by
// its ramp, and walls, poles and step faces stay non-traversable.

#include <gtest/gtest.h>

#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/traversability.hpp>

#include "planning/analytic_maps.hpp"
#include "planning/sim_scenes.hpp"
#include "test_support.hpp"

namespace strata::planning {
namespace {

using namespace test;
namespace st = strata::test;

constexpr double kDeckTop = 1.0;
const double kRampAngle = 14.0 * M_PI / 180.0;

// Ground; a 14 degree ramp along +x up to x = 4; an abutment wall under the deck's edge from the
// ground to the deck (x 4 to 4.5); a deck on to x = 9 (its sides and far end open, 0.8 m over
// the ground); and a pillar under its far end.
std::string deck_world(const std::filesystem::path& dir, bool with_ramp) {
  const double x0 = 4.0 - kDeckTop / std::tan(kRampAngle);
  std::string m = st::aabb_model("ground", -4, -4, -0.2, 14, 4, 0) +
                  st::aabb_model("abutment", 4.0, -1, 0, 4.5, 1, kDeckTop - 0.2) +
                  st::aabb_model("deck", 4.0, -1, kDeckTop - 0.2, 9, 1, kDeckTop) +
                  st::aabb_model("pillar", 8.6, -0.2, 0, 9, 0.2, kDeckTop - 0.2);
  if (with_ramp) m += ramp_model("ramp", x0, kDeckTop, kRampAngle, -1, 1);
  return st::write_world(dir, with_ramp ? "deck.sdf" : "deck_no_ramp.sdf", m);
}

struct Truth {
  sim::RayCaster world;
  mapping::MlsMap map;
  mapping::TraversabilityMap layer;
  explicit Truth(const std::string& path)
      : world(sim::load_world(path)),
        map(sim::ground_truth_map(world)),
        layer(mapping::compute_traversability(map)) {}
  // The patch at (x, y) whose top is closest to z.
  mapping::PatchRef at_xyz(double x, double y, double z) const {
    return *locate_patch(map, layer, x, y, z);
  }
};

TEST(VerticalTop, ARampLandingOnADeckOverAWallIsDrivableEndToEnd) {
  const Truth t(deck_world(st::temp_dir("vtop"), true));
  // The row where the ramp meets the abutment holds vertical patches (their cells reach down the
  // wall's face to the ground), topped level with ramp and deck: traversable by their top.
  int landing = 0;
  for (int cx = 38; cx <= 42; ++cx) {
    const mapping::PatchRange cell = t.map.patches({cx, 0});
    for (int i = 0; i < cell.size(); ++i) {
      if (cell[i].is_vertical() && std::abs(cell[i].mean - kDeckTop) < 0.05 &&
          *t.layer.value({{cx, 0}, i}) > 0.0f)
        ++landing;
    }
  }
  EXPECT_GT(landing, 0);
  PlannerParams p;
  p.time_limit = 5.0;
  MlsPlanner planner(t.map, t.layer, p);
  const Eigen::Vector3d start(-2.0, 0.0, 0.0), goal(7.0, 0.0, kDeckTop);
  const PlanResult r = planner.plan(start, goal);
  ASSERT_EQ(r.status, PlanStatus::exact) << r.message;
  EXPECT_NEAR(r.waypoints.back().z(), kDeckTop, 0.05);
  const Drive d = drive_path(t.world, r.waypoints);
  EXPECT_TRUE(d.reached) << d.stop;
  ASSERT_FALSE(d.at.empty());
  EXPECT_NEAR(d.at.back().x(), goal.x(), 0.05);
  EXPECT_GT(d.at.back().z(), kDeckTop);  // the base stands on the deck
}

TEST(VerticalTop, ADeckWithOpenEdgesIsEnteredOnlyByItsRamp) {
  const Truth t(deck_world(st::temp_dir("vtop"), true));
  // The deck's open side and far edge: no patch up there has 8 neighbours.
  for (double x = 5.0; x < 8.9; x += 0.5) {
    EXPECT_FLOAT_EQ(*t.layer.value(t.at_xyz(x, 0.95, kDeckTop)), 0.0f) << x;
  }
  EXPECT_FLOAT_EQ(*t.layer.value(t.at_xyz(8.95, 0.0, kDeckTop)), 0.0f);
  PlannerParams p;
  p.time_limit = 5.0;
  MlsPlanner planner(t.map, t.layer, p);
  // From the ground beside the deck to its middle: around to the ramp and up, not over the side.
  const Eigen::Vector3d beside(6.5, 2.5, 0.0), on(6.5, 0.0, kDeckTop);
  const PlanResult r = planner.plan(beside, on);
  ASSERT_EQ(r.status, PlanStatus::exact) << r.message;
  EXPECT_TRUE(planner.check_path(r.waypoints).valid);
  EXPECT_GT(r.length, 2.0 * (6.5 - 2.0));  // back to the ramp's foot and up again
  for (std::size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
    const bool climbs = r.waypoints[i + 1].z() - r.waypoints[i].z() > 0.3;
    if (climbs) {
      EXPECT_LT(std::min(r.waypoints[i].x(), r.waypoints[i + 1].x()), 4.0)
          << "climbs the deck's side";
    }
  }
  // Without the ramp there is no way up at all.
  const Truth bare(deck_world(st::temp_dir("vtop"), false));
  MlsPlanner none(bare.map, bare.layer, p);
  EXPECT_EQ(none.plan(Eigen::Vector3d(-2.0, 0.0, 0.0), on).status, PlanStatus::no_path);
}

TEST(VerticalTop, WallsPolesAndStepFacesStayNonTraversable) {
  const auto dir = st::temp_dir("vtop");
  const std::string path = st::write_world(
      dir, "obstacles.sdf",
      st::aabb_model("ground", -5, -5, -0.2, 5, 5, 0) +
          st::aabb_model("thin_wall", -3.05, -2, 0, -2.95, 2, 2.0) +
          st::model_xml("pole", st::pose_xml(0.05, 3.05, 1.0),
                        "<cylinder><radius>0.06</radius><length>2.0</length></cylinder>") +
          st::aabb_model("step", 2.0, -2, 0, 4.5, 2, 0.15));
  const Truth t(path);
  auto all_zero = [&](double x, double y) {
    const mapping::CellIndex c = t.map.cell_at(x, y);
    const mapping::PatchRange cell = t.map.patches(c);
    for (int i = 0; i < cell.size(); ++i) {
      if (*t.layer.value({c, i}) > 0.0f) return false;
    }
    return !cell.empty();
  };
  for (double y = -1.5; y <= 1.5; y += 0.25) {
    EXPECT_TRUE(all_zero(-3.0, y)) << "thin wall at y " << y;
    EXPECT_TRUE(all_zero(2.0, y)) << "step face at y " << y;
  }
  EXPECT_TRUE(all_zero(0.05, 3.05)) << "pole";
  EXPECT_GT(*t.layer.value(t.at_xyz(3.3, 0.0, 0.15)), 0.0f);  // the step's top is fine
  EXPECT_GT(*t.layer.value(t.at_xyz(0.0, 0.0, 0.0)), 0.0f);
}

TEST(VerticalTop, AThickWallSeenOnlyFromItsSidesStaysNonTraversable) {
  // A wall 0.6 m thick and 2 m high, scanned by the robot's laser (0.6 m up) from both sides: its
  // top is never seen, its faces become vertical patches, its inside stays unknown.
  const std::string path = st::write_world(st::temp_dir("vtop"), "thick.sdf",
                                           st::aabb_model("ground", -6, -6, -0.2, 6, 6, 0) +
                                               st::aabb_model("wall", -0.3, -3, 0, 0.3, 3, 2.0));
  const sim::RayCaster world(sim::load_world(path));
  mapping::MlsMap map;
  for (const double x : {-2.0, 2.0}) {
    sim::SimulatedRobot robot(world, pioneer(), x, 0.0, x < 0 ? 0.0 : M_PI, exact_robot());
    robot::RobotScan s = robot.take_scan(data::TiltScanPattern{});
    s.scan.T_world_sensor = robot.T_world_odom_for_evaluation() * s.scan.T_world_sensor;
    mapping::insert_scan(map, s.scan);
  }
  const mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  int vertical = 0, unknown = 0;
  for (int cx = -3; cx <= 2; ++cx) {  // cells x in [-0.3, 0.3)
    for (int cy = -20; cy <= 20; ++cy) {
      const mapping::PatchRange cell = map.patches({cx, cy});
      unknown += cell.empty();
      for (int i = 0; i < cell.size(); ++i) {
        vertical += cell[i].is_vertical();
        EXPECT_FLOAT_EQ(*layer.value({{cx, cy}, i}), 0.0f)
            << "cell " << cx << ", " << cy << " patch " << i;
      }
    }
  }
  EXPECT_GT(vertical, 20);
  EXPECT_GT(unknown, 0);  // the inside: the top was never seen
}

}  // namespace
}  // namespace strata::planning
