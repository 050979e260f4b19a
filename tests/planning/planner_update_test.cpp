// The planner as a layer of the map (DESIGN.md 2, issue 8): after real scans its graph equals a
// fresh one and it still plans correctly; it follows the caller's traversability parameters;
// a stale or missed change is handled, never silently used.

#include <gtest/gtest.h>

#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_delta.hpp>

#include "planning/analytic_maps.hpp"

namespace strata::planning {
namespace {

using namespace test;

TEST(PlannerUpdate, AfterRealScansTheGraphEqualsAFreshOneAndPlansStayCorrect) {
  const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
  const data::AnalyticScene room = data::demo_room_scene();
  mapping::MlsMap map;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(-2.0, 0.5, 0.6);
  mapping::insert_scan(map, data::simulate_scan(room, pose, dirs, 30.0, 0.01, 1));
  mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  PlannerParams p;
  p.time_limit = 2.0;
  MlsPlanner planner(map, layer, p);
  for (int k = 0; k < 3; ++k) {
    pose.translation() = Eigen::Vector3d(-1.0 + 1.5 * k, -1.0 + 0.7 * k, 0.6);
    const mapping::InsertStats st =
        mapping::insert_scan(map, data::simulate_scan(room, pose, dirs, 30.0, 0.01, 2 + k));
    mapping::update_traversability(layer, map, st.delta);
    planner.update(map, st.delta);
    EXPECT_EQ(planner.revision(), map.revision());
    EXPECT_TRUE(planner.graph() == build_patch_graph(map, layer)) << "after scan " << k;
  }
  // Plans between far apart patches of the scanned floor (the ceiling, seen from below, looks
  // like a floor to traversability too): valid and near the optimum.
  const Scene truth(map);
  const PatchGraph& g = truth.graph;
  std::uint32_t a = 0, b = 0;
  double best = 0.0;
  for (std::uint32_t u = 0; u < g.nodes(); u += 97) {
    for (std::uint32_t v = 0; v < g.nodes(); v += 89) {
      if (g.traversability[u] < 0.8f || g.traversability[v] < 0.8f ||
          g.component(u) != g.component(v) || std::abs(g.centre[u].z()) > 0.3f ||
          std::abs(g.centre[v].z()) > 0.3f) {
        continue;
      }
      const double d = (g.centre[u] - g.centre[v]).head<2>().norm();
      if (d > best) best = d, a = u, b = v;
    }
  }
  ASSERT_GT(best, 3.0);
  const Eigen::Vector3d from = g.centre[a].cast<double>(), to = g.centre[b].cast<double>();
  expect_valid_and_near_optimal(truth, planner, planner.plan(from, to), from, to);
}

TEST(PlannerUpdate, FollowsTheCallersTraversabilityParameters) {
  // A wider robot: K = 3 propagation passes, so a change reaches 5 cells and the graph 6.
  mapping::TraversabilityParams tp;
  tp.robot_radius = 0.45;
  ASSERT_EQ(mapping::propagation_iterations(tp, kRes), 3);
  ASSERT_EQ(mapping::change_reach(tp, kRes), 5);
  mapping::MlsMap map = terrain(
      0, 80, 0, 60, [](int, int) { return std::vector<mapping::Patch>{surface_patch(0.0f)}; });
  mapping::TraversabilityMap layer = mapping::compute_traversability(map, tp);
  PlannerParams p;
  p.traversability = tp;
  p.footprint.width = 0.9;
  p.footprint.length = 0.9;
  MlsPlanner planner(map, layer, p);
  std::vector<mapping::CellEdit> box;
  for (int y = 25; y < 35; ++y) {
    for (int x = 35; x < 45; ++x) box.push_back({{x, y}, {wall_patch(0.0f, 1.0f)}});
  }
  const mapping::MapDelta d = mapping::apply_edits(map, box);
  mapping::update_traversability(layer, map, d, tp);
  planner.update(map, d);
  const PatchGraph fresh = build_patch_graph(map, layer);
  EXPECT_TRUE(planner.graph() == fresh);
  // Four rings around the box are zero (fewer than 8 neighbours' ring, then 3 passes).
  EXPECT_FLOAT_EQ(planner.graph().traversability[*planner.graph().node({{31, 30}, 0})], 0.0f);
  EXPECT_GT(planner.graph().traversability[*planner.graph().node({{30, 30}, 0})], 0.0f);
}

TEST(PlannerUpdate, AStaleLayerIsAnErrorAndAMissedChangeIsRecomputed) {
  mapping::MlsMap map = terrain(
      0, 60, 0, 40, [](int, int) { return std::vector<mapping::Patch>{surface_patch(0.0f)}; });
  mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  MlsPlanner planner(map, layer, {});
  std::vector<mapping::CellEdit> wall;
  for (int y = 0; y < 40; ++y) wall.push_back({{30, y}, {wall_patch(0.0f, 1.0f)}});
  const mapping::MapDelta d = mapping::apply_edits(map, wall);
  EXPECT_THROW(planner.update(map, d), std::logic_error);  // traversability not updated yet
  EXPECT_THROW(planner.plan(at(5, 20), at(55, 20)), std::logic_error);
  mapping::update_traversability(layer, map, d);
  // The planner never saw d: its next query recomputes in full and sees the wall.
  const PlanResult r = planner.plan(at(5, 20), at(55, 20));
  EXPECT_EQ(r.status, PlanStatus::no_path) << r.message;
  EXPECT_EQ(planner.revision(), map.revision());
  const mapping::MlsMap other = map;
  EXPECT_THROW(planner.update(other, d), std::invalid_argument);
  // A full delta (a rebuilt map) recomputes too.
  const mapping::MapDelta full = mapping::replace_map(
      map, terrain(0, 60, 0, 40,
                   [](int, int) { return std::vector<mapping::Patch>{surface_patch(0.0f)}; }));
  mapping::update_traversability(layer, map, full);
  planner.update(map, full);
  EXPECT_TRUE(planner.graph() == build_patch_graph(map, layer));
  EXPECT_EQ(planner.plan(at(5, 20), at(55, 20)).status, PlanStatus::exact);
}

}  // namespace
}  // namespace strata::planning
