#include <gtest/gtest.h>

#include <strata/exploration/travel_costs.hpp>
#include <strata/planning/dijkstra.hpp>

#include "mapping/terrain.hpp"

namespace strata::exploration {
namespace {

using mapping::MlsMap;
using mapping::Patch;
using mapping::test::surface_patch;
using mapping::test::terrain;

// 3 x 3 m of floor; `hole` cells around (15, 15) unknown; a platform 1 m up at x 24..28 (no
// ramp: unreachable).
MlsMap floor_map(int hole) {
  return terrain(0, 30, 0, 30, [hole](int x, int y) {
    if (std::abs(x - 15) < hole && std::abs(y - 15) < hole) return std::vector<Patch>{};
    if (x >= 24 && x <= 28 && y >= 10 && y <= 14) return std::vector<Patch>{surface_patch(1.0f)};
    return std::vector<Patch>{surface_patch(0.0f)};
  });
}

TEST(TravelCosts, AreThoseOfOneDijkstraFromTheRobotsPatch) {
  const MlsMap map = floor_map(0);
  const auto trav = mapping::compute_traversability(map);
  const auto costs = compute_travel_costs(map, trav, Eigen::Vector3d(1.55, 1.55, 0.0));
  ASSERT_TRUE(costs);
  EXPECT_EQ(costs->start(), (mapping::PatchRef{{15, 15}, 0}));
  EXPECT_EQ(costs->cost(costs->start()), 0.0);

  // The reference: the planning graph and Dijkstra directly.
  const planning::PatchGraph g = planning::build_patch_graph(map, trav);
  const planning::DijkstraResult d = planning::dijkstra(g, *g.node({{15, 15}, 0}));
  const mapping::PatchRef goal{{15, 25}, 0};
  ASSERT_TRUE(costs->cost(goal));
  EXPECT_DOUBLE_EQ(*costs->cost(goal), d.cost[*g.node(goal)]);
  EXPECT_NEAR(*costs->cost(goal), 1.0, 1e-5);  // 10 cells straight on perfect floor
  const auto path = costs->path(goal);
  ASSERT_EQ(path.size(), 11u);
  EXPECT_EQ(path.front(), costs->start());
  EXPECT_EQ(path.back(), goal);

  // The platform has no way up; the border of the map is not traversable (fewer neighbours).
  EXPECT_FALSE(costs->cost({{26, 12}, 0}));
  EXPECT_TRUE(costs->path({{26, 12}, 0}).empty());
  EXPECT_FALSE(costs->cost({{0, 0}, 0}));
  EXPECT_FALSE(costs->cost({{15, 15}, 3}));
  EXPECT_LT(costs->reachable_count(), map.patch_count());
  EXPECT_GT(costs->reachable_count(), 500u);
}

TEST(TravelCosts, StartFromTheNearestTraversablePatchWhenTheRobotsOwnIsUnseen) {
  // The laser does not see the ground under the robot: a 5 x 5 hole where it stands.
  const MlsMap map = floor_map(3);
  const auto trav = mapping::compute_traversability(map);
  const Eigen::Vector3d ground(1.55, 1.55, 0.0);
  const auto costs = compute_travel_costs(map, trav, ground);
  ASSERT_TRUE(costs);
  const mapping::PatchRef s = costs->start();
  EXPECT_GT(*trav.value(s), 0.0f);
  EXPECT_LE((map.cell_center(s.cell) - ground.head<2>()).norm(), 1.0);
  EXPECT_GE((map.cell_center(s.cell) - ground.head<2>()).norm(), 0.3);
  TravelParams none;
  none.start_search_radius = 0.0;
  EXPECT_FALSE(compute_travel_costs(map, trav, ground, none));
  // Off the map altogether.
  EXPECT_FALSE(compute_travel_costs(map, trav, Eigen::Vector3d(50.0, 50.0, 0.0)));
  TravelParams bad;
  bad.cost.penalty_weight = -1.0;
  EXPECT_THROW(compute_travel_costs(map, trav, ground, bad), std::invalid_argument);
}

}  // namespace
}  // namespace strata::exploration
