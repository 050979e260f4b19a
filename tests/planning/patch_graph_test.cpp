// The patch graph as a layer of the map (DESIGN.md 2): updated from deltas it equals a graph built
// from scratch, after real scans, merges, cleared cells and new tiles alike.

#include <gtest/gtest.h>

#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/patch_graph.hpp>

#include "planning/analytic_maps.hpp"

namespace strata::planning {
namespace {

using namespace test;

// Every edge joins a used node to a used node of an adjacent cell, as the graph promises.
void expect_well_formed(const PatchGraph& g) {
  for (const PatchGraph::Block& b : g.blocks) {
    for (std::uint32_t u = b.first; u < b.first + b.count(); ++u) {
      const mapping::PatchRef ru = g.ref(u);
      ASSERT_EQ(*g.node(ru), u);
      for (std::size_t k = 0; k < 8; ++k) {
        const std::uint32_t v = g.edge_target[8 * std::size_t{u} + k];
        if (v == PatchGraph::kNoEdge) continue;
        ASSERT_LT(v, g.nodes());
        const PatchGraph::Block& bv = g.blocks[g.node_block[v]];
        ASSERT_GE(v, bv.first);
        ASSERT_LT(v, bv.first + bv.count());
        const mapping::PatchRef rv = g.ref(v);
        EXPECT_EQ(rv.cell.x - ru.cell.x, mapping::kNeighbourOffsets[k][0]);
        EXPECT_EQ(rv.cell.y - ru.cell.y, mapping::kNeighbourOffsets[k][1]);
        EXPECT_EQ(g.component(u), g.component(v));
      }
    }
  }
}

TEST(PatchGraph, UpdatedFromTheDeltasOfRealScansItEqualsAFullBuild) {
  // The analytic room (a table, a gallery over a passage, a step, a pillar) scanned from a walk
  // through it: each scan adds cells, updates patches and merges some.
  const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
  const data::AnalyticScene room = data::demo_room_scene();
  mapping::MlsMap map;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(-2.0, 0.5, 0.6);
  mapping::insert_scan(map, data::simulate_scan(room, pose, dirs, 30.0, 0.01, 1));
  mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  PatchGraph graph = build_patch_graph(map, layer);
  std::size_t renumbered = 0, recomputed = 0;
  for (int k = 0; k < 4; ++k) {
    pose.translation() = Eigen::Vector3d(-1.0 + 1.2 * k, -1.0 + 0.6 * k, 0.6);
    const mapping::InsertStats st =
        mapping::insert_scan(map, data::simulate_scan(room, pose, dirs, 30.0, 0.01, 2 + k));
    mapping::update_traversability(layer, map, st.delta);
    const GraphUpdate u = update_patch_graph(graph, map, layer, st.delta);
    EXPECT_FALSE(u.full);
    renumbered += u.tiles_renumbered;
    recomputed += u.nodes_recomputed;
    EXPECT_EQ(graph.revision, map.revision());
    const PatchGraph fresh = build_patch_graph(map, layer);
    EXPECT_TRUE(graph == fresh) << "after scan " << k;
    expect_well_formed(graph);
  }
  EXPECT_GT(renumbered, 0u);  // the scans changed patch counts somewhere
  EXPECT_LT(recomputed, 4 * graph.nodes());
  EXPECT_GT(graph.traversable_nodes, 5000u);
}

TEST(PatchGraph, MergesClearedCellsAndNewTilesLeaveNoDanglingEdges) {
  // A floor with a shelf level in a band of cells; then edits that merge the two levels, clear a
  // block of cells, fill a new tile far away and grow a tile past its spare ids.
  mapping::MlsMap map = terrain(0, 64, 0, 64, [](int x, int) {
    if (x >= 20 && x < 26)
      return std::vector<mapping::Patch>{surface_patch(0.0f), surface_patch(0.9f)};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  });
  mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  PatchGraph graph = build_patch_graph(map, layer);
  auto apply = [&](const std::vector<mapping::CellEdit>& edits) {
    const mapping::MapDelta d = mapping::apply_edits(map, edits);
    mapping::update_traversability(layer, map, d);
    const GraphUpdate u = update_patch_graph(graph, map, layer, d);
    EXPECT_FALSE(u.full);
    EXPECT_TRUE(graph == build_patch_graph(map, layer));
    expect_well_formed(graph);
  };
  std::vector<mapping::CellEdit> merge, clear, fresh, crowd;
  for (int y = 10; y < 30; ++y) {
    for (int x = 20; x < 23; ++x) merge.push_back({{x, y}, {wall_patch(0.0f, 0.9f)}});
  }
  apply(merge);
  for (int y = 40; y < 48; ++y) {
    for (int x = 30; x < 40; ++x) clear.push_back({{x, y}, {}});
  }
  apply(clear);
  for (int y = 200; y < 210; ++y) {
    for (int x = 200; x < 210; ++x) fresh.push_back({{x, y}, {surface_patch(0.0f)}});
  }
  apply(fresh);
  // Three levels in many cells of one tile: more patches than its block has spare ids.
  for (int y = 32; y < 64; ++y) {
    for (int x = 32; x < 48; ++x)
      crowd.push_back({{x, y}, {surface_patch(0.0f), surface_patch(1.0f), surface_patch(2.0f)}});
  }
  apply(crowd);
}

TEST(PatchGraph, AMissedRevisionOrAFullDeltaRebuildsIt) {
  mapping::MlsMap map = terrain(
      0, 40, 0, 40, [](int, int) { return std::vector<mapping::Patch>{surface_patch(0.0f)}; });
  mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  PatchGraph graph = build_patch_graph(map, layer);
  mapping::apply_edits(map,
                       {{{10, 10}, {wall_patch(0.0f, 1.0f)}}});  // a change the graph never sees
  const mapping::MapDelta d = mapping::apply_edits(map, {{{30, 30}, {wall_patch(0.0f, 1.0f)}}});
  layer = mapping::compute_traversability(map);
  EXPECT_TRUE(update_patch_graph(graph, map, layer, d).full);
  EXPECT_TRUE(graph == build_patch_graph(map, layer));
  EXPECT_FLOAT_EQ(graph.traversability[*graph.node({{10, 10}, 0})], 0.0f);
  // A traversability layer behind the map is a broken precondition.
  const mapping::MapDelta e = mapping::apply_edits(map, {{{5, 5}, {surface_patch(0.02f)}}});
  EXPECT_THROW(update_patch_graph(graph, map, layer, e), std::logic_error);
}

TEST(PatchGraph, EqualityComparesValuesEdgesAndComponents) {
  const Scene s(terrain(0, 40, 0, 40, [](int x, int) {
    return std::vector<mapping::Patch>{x == 20 ? wall_patch(0.0f, 2.0f) : surface_patch(0.0f)};
  }));
  EXPECT_TRUE(s.graph == build_patch_graph(s.map, s.layer));
  EXPECT_NE(s.graph.component(s.node(at(10, 10))), s.graph.component(s.node(at(30, 10))));
  PatchGraph cost = s.graph;
  const std::uint32_t u = s.node(at(10, 10));
  cost.edge_cost[8 * std::size_t{u}] += 0.01f;
  EXPECT_FALSE(cost == s.graph);
  PatchGraph edge = s.graph;
  edge.edge_target[8 * std::size_t{u} + 2] = PatchGraph::kNoEdge;
  EXPECT_FALSE(edge == s.graph);
  PatchGraph joined = s.graph;  // both sides of the wall in one component
  for (auto& root : joined.component_root) root = 0;
  EXPECT_FALSE(joined == s.graph);
}

}  // namespace
}  // namespace strata::planning
