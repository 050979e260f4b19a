// Travel costs to every patch at once (DESIGN.md 4): the bucket-queue Dijkstra against a heap
// reference and A*, paths that sum to their costs, and costs that outlive a change of the graph.

#include <gtest/gtest.h>

#include <queue>
#include <random>
#include <strata/mapping/map_delta.hpp>
#include <strata/planning/travel_costs.hpp>

#include "planning/analytic_maps.hpp"

namespace strata::planning {
namespace {

using namespace test;

// Hills, a few platforms and rough bands: varied traversability, so eq. (1) penalties vary
// from nothing to many metres per step.
Scene varied_scene() {
  return Scene(terrain(0, 120, 0, 90, [](int x, int y) {
    const bool platform = (x % 30 >= 10 && x % 30 < 14) && y > 8 && y < 70;
    float z = (x > 50 && x < 85) ? 0.0f : 0.15f * std::sin(0.11f * x) * std::cos(0.07f * y);
    // Nearly as rough as traversable ground gets (t about 0.016): steps of 60 m-equivalents, beyond
    // the Dijkstra's ring of buckets.
    if (x > 60 && x < 75) z = ((x + y) % 2 == 0) ? 0.0499f : -0.0499f;
    return std::vector<mapping::Patch>{surface_patch(platform ? z + 0.4f : z)};
  }));
}

// Plain Dijkstra with a binary heap and lazy deletion: the textbook reference.
std::vector<double> reference_costs(const PatchGraph& g, std::uint32_t source) {
  std::vector<double> cost(g.nodes(), DijkstraResult::kUnreachable);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [c, u] = open.top();
    open.pop();
    if (c > cost[u]) continue;
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint32_t v = g.edge_target[8 * std::size_t{u} + k];
      if (v == PatchGraph::kNoEdge) continue;
      const double nc = c + g.edge_cost[8 * std::size_t{u} + k];
      if (nc < cost[v]) {
        cost[v] = nc;
        open.push({nc, v});
      }
    }
  }
  return cost;
}

TEST(TravelCosts, BucketDijkstraEqualsTheHeapReference) {
  const Scene s = varied_scene();
  for (const Eigen::Vector3d& from : {at(3, 45), at(100, 80), at(66, 20)}) {
    const std::uint32_t source = s.node(from);
    const DijkstraResult d = dijkstra(s.graph, source);
    const std::vector<double> ref = reference_costs(s.graph, source);
    std::size_t reached = 0;
    double largest_step = 0.0;
    for (std::uint32_t v = 0; v < s.graph.nodes(); ++v) {
      ASSERT_EQ(d.cost[v], ref[v]) << "node " << v;  // the same sums: exactly equal
      reached += d.reachable(v);
      if (d.parent[v] >= 0)
        largest_step =
            std::max(largest_step, d.cost[v] - d.cost[static_cast<std::size_t>(d.parent[v])]);
    }
    EXPECT_EQ(reached, d.settled);
    EXPECT_GT(reached, s.graph.traversable_nodes / 2);
    EXPECT_GT(largest_step, 5.0);  // steps far beyond the ring of buckets were taken too
  }
}

TEST(TravelCosts, EveryGoalGetsTheExactCostAndAPathThatSumsToIt) {
  const Scene s = varied_scene();
  const mapping::PatchRef source = s.graph.ref(s.node(at(3, 45)));
  const TravelCosts costs = travel_costs(s.graph, source);
  EXPECT_TRUE(costs.source_traversable());
  EXPECT_EQ(costs.revision(), s.map.revision());
  EXPECT_DOUBLE_EQ(costs.cost(source), 0.0);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> gx(0, 119), gy(0, 89);
  int reachable = 0, unreachable = 0;
  for (int i = 0; i < 60; ++i) {
    const mapping::PatchRef goal{{gx(rng), gy(rng)}, 0};
    const std::uint32_t gn = *s.graph.node(goal);
    const AStarResult exact = astar(s.graph, *s.graph.node(source), gn);
    if (!std::isfinite(exact.cost)) {
      EXPECT_FALSE(costs.reachable(goal));
      EXPECT_TRUE(costs.path(goal).empty());
      ++unreachable;
      continue;
    }
    ++reachable;
    EXPECT_NEAR(costs.cost(goal), exact.cost, 1e-9 * (1.0 + exact.cost));
    const std::vector<mapping::PatchRef> path = costs.path(goal);
    ASSERT_GE(path.size(), 1u);
    EXPECT_EQ(path.front(), source);
    EXPECT_EQ(path.back(), goal);
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const std::uint32_t u = *s.graph.node(path[k]), v = *s.graph.node(path[k + 1]);
      bool edge = false;
      for (std::size_t e = 0; e < 8; ++e) {
        if (s.graph.edge_target[8 * std::size_t{u} + e] != v) continue;
        sum += s.graph.edge_cost[8 * std::size_t{u} + e];
        edge = true;
      }
      ASSERT_TRUE(edge) << "step " << k << " is not an edge";
    }
    EXPECT_NEAR(sum, costs.cost(goal), 1e-6 * (1.0 + sum));
  }
  EXPECT_GT(reachable, 30);
  EXPECT_GT(unreachable, 0);                       // platform tops
  EXPECT_FALSE(costs.reachable({{500, 500}, 0}));  // not a patch of the map
  EXPECT_THROW(travel_costs(s.graph, {{500, 500}, 0}), std::invalid_argument);
}

TEST(TravelCosts, StayUsableAfterTheGraphChanges) {
  mapping::MlsMap map = terrain(
      0, 80, 0, 40, [](int, int) { return std::vector<mapping::Patch>{surface_patch(0.0f)}; });
  mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  PatchGraph graph = build_patch_graph(map, layer);
  const mapping::PatchRef source{{5, 20}, 0}, goal{{70, 20}, 0};
  const TravelCosts before = travel_costs(graph, source);
  EXPECT_NEAR(before.cost(goal), octile(65, 0), 1e-5);
  // A wall across the map with a gap, and a second level in many cells of the source's tile:
  // ids move, patches change.
  std::vector<mapping::CellEdit> edits;
  for (int y = 0; y < 30; ++y) edits.push_back({{40, y}, {wall_patch(0.0f, 1.5f)}});
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x)
      edits.push_back({{x, y}, {surface_patch(0.0f), surface_patch(1.0f)}});
  }
  const mapping::MapDelta d = mapping::apply_edits(map, edits);
  mapping::update_traversability(layer, map, d);
  update_patch_graph(graph, map, layer, d);
  // The old costs still describe the old map, path included.
  EXPECT_NEAR(before.cost(goal), octile(65, 0), 1e-5);
  EXPECT_EQ(before.path(goal).size(), 66u);
  EXPECT_LT(before.revision(), map.revision());
  const TravelCosts after = travel_costs(graph, source);
  EXPECT_EQ(after.revision(), map.revision());
  EXPECT_GT(after.cost(goal), before.cost(goal) + 0.5);  // around the wall
  EXPECT_NEAR(after.cost(goal), astar(graph, *graph.node(source), *graph.node(goal)).cost, 1e-9);
}

TEST(TravelCosts, FromThePlannerAtAPosition) {
  const Scene s = varied_scene();
  PlannerParams p;
  p.time_limit = 2.0;
  MlsPlanner planner(s.map, s.layer, p);
  const TravelCosts costs = planner.travel_costs(at(3, 45));
  EXPECT_EQ(costs.source(), *locate_patch(s.map, s.layer, at(3, 45).x(), at(3, 45).y(), 0.0));
  const auto goal = planner.patch_at(at(110, 45));
  ASSERT_TRUE(goal);
  EXPECT_NEAR(costs.cost(*goal), s.dijkstra_cost(at(3, 45), at(110, 45)), 1e-9);
  EXPECT_THROW(planner.travel_costs(at(500, 500)), std::invalid_argument);
}

}  // namespace
}  // namespace strata::planning
