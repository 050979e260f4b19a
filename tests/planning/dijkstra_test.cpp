#include <gtest/gtest.h>

#include "planning/analytic_maps.hpp"

namespace strata::planning {
namespace {

using namespace test;

std::vector<mapping::Patch> floor0(int, int) { return {surface_patch(0.0f)}; }

TEST(StepCost, IsPaperEquationOne) {
  EXPECT_DOUBLE_EQ(step_cost(0.1, 1.0, 1.0), 0.1);
  EXPECT_DOUBLE_EQ(step_cost(0.1, 0.5, 2.0), 0.1 + 2.0 * (1.0 / 0.5 - 1.0));
}

TEST(Dijkstra, FlatFloorGivesTheOctileDistance) {
  const Scene s(terrain(0, 40, 0, 40, floor0));
  EXPECT_NEAR(s.dijkstra_cost(at(10, 10), at(30, 15)), octile(20, 5), 1e-5);
  EXPECT_NEAR(s.dijkstra_cost(at(10, 10), at(10, 30)), octile(0, 20), 1e-5);
  const DijkstraResult r = dijkstra(s.graph, s.node(at(10, 10)));
  const auto path = extract_path(r, s.node(at(30, 15)));
  ASSERT_EQ(path.size(), 21u);  // 20 steps, one cell each
  EXPECT_EQ(path.front(), s.node(at(10, 10)));
  EXPECT_EQ(path.back(), s.node(at(30, 15)));
}

TEST(Dijkstra, RampWithinTheLimitCostsItsSlopeAndPenalty) {
  // A 10 degree ramp everywhere: t = 0.6, each step along it is 0.1 / cos(10 deg) long.
  const Scene s(terrain(0, 60, 0, 30, [](int x, int) {
    return std::vector<mapping::Patch>{surface_patch(mapping::test::ramp_height(x, -100, 10.0))};
  }));
  EXPECT_NEAR(s.t(30, 15), 0.6f, 1e-5f);
  const double step = kRes / std::cos(10.0 * M_PI / 180.0) + (1.0 / 0.6 - 1.0);
  const double z0 = mapping::test::ramp_height(10, -100, 10.0),
               z1 = mapping::test::ramp_height(50, -100, 10.0);
  EXPECT_NEAR(s.dijkstra_cost(at(10, 15, z0), at(50, 15, z1)), 40 * step, 1e-3);
}

TEST(Dijkstra, RampBeyondTheLimitLeavesTheTopUnreachable) {
  const Scene s(terrain(0, 80, 0, 30, [](int x, int) {
    const float z = x < 20 ? 0.0f
                           : (x < 40 ? mapping::test::ramp_height(x, 20, 30.0)
                                     : mapping::test::ramp_height(40, 20, 30.0));
    return std::vector<mapping::Patch>{surface_patch(z)};
  }));
  const double top = mapping::test::ramp_height(40, 20, 30.0);
  EXPECT_FLOAT_EQ(s.t(30, 15), 0.0f);
  EXPECT_FALSE(std::isfinite(s.dijkstra_cost(at(10, 15), at(60, 15, top))));
}

TEST(Dijkstra, AroundAPlatformTooHighToClimb) {
  // A 0.3 m platform: the floor next to it has a step neighbour (base 0), one pass grows that by
  // one cell, so cells x in [23, 37), y in [13, 27) are blocked; the optimum passes a corner.
  const Scene s(terrain(0, 60, 0, 40, [](int x, int y) {
    const bool up = x >= 25 && x < 35 && y >= 15 && y < 25;
    return std::vector<mapping::Patch>{surface_patch(up ? 0.3f : 0.0f)};
  }));
  for (int x = 23; x < 37; ++x) EXPECT_FLOAT_EQ(s.t(x, 13), 0.0f) << x;
  EXPECT_FLOAT_EQ(s.t(22, 20), 1.0f);
  EXPECT_FLOAT_EQ(s.t(30, 12), 1.0f);
  // Over the top row y = 27 from x = 23 to x = 36 (or the bottom row y = 12, the same by symmetry).
  const double expected = octile(23 - 10, 27 - 20) + (36 - 23) * kRes + octile(50 - 36, 27 - 20);
  EXPECT_NEAR(s.dijkstra_cost(at(10, 20), at(50, 20)), expected, 1e-5);
}

TEST(Dijkstra, SmallStepAndRoughBandCostWhatTheirStraightCrossingCosts) {
  // Bands across the whole map, uniform along y: a 0.08 m step up and down, then rough ground
  // (ridges of +-3 cm). Moving along y gains nothing, so the straight crossing is optimal; its
  // cost is eq. (1) summed along it.
  const Scene s(terrain(0, 80, 0, 30, [](int x, int) {
    float z = (x >= 20 && x < 30) ? 0.08f : 0.0f;
    if (x >= 45 && x < 55) z = (x % 2 == 0) ? 0.03f : -0.03f;
    return std::vector<mapping::Patch>{surface_patch(z)};
  }));
  EXPECT_GT(s.t(19, 15), 0.0f);
  EXPECT_LT(s.t(19, 15), 0.5f);  // the step's edge is steep and rough in the plane fit
  double expected = 0.0;
  for (int x = 11; x <= 70; ++x) {
    const double dz = s.map.patches({x, 15})[0].mean - s.map.patches({x - 1, 15})[0].mean;
    expected += step_cost(std::hypot(kRes, dz), s.t(x, 15), 1.0);
  }
  const double z_end = s.map.patches({70, 15})[0].mean;
  const double cost = s.dijkstra_cost(at(10, 15), at(70, 15, z_end));
  EXPECT_NEAR(cost, expected, 1e-4);
  EXPECT_LT(s.t(50, 15), 0.9f);  // the ridges are rough: t_r = 1 - (8/9 h^2) / max_roughness
}

TEST(AStar, GivesDijkstrasCostWithLessWork) {
  const Scene s(terrain(0, 80, 0, 60, [](int x, int y) {
    const bool up = (x % 20 >= 8 && x % 20 < 12) && y > 5 && y < 50;
    return std::vector<mapping::Patch>{surface_patch(up ? 0.3f : 0.05f * std::sin(0.2f * x))};
  }));
  const std::uint32_t source = s.node(at(3, 30));
  const DijkstraResult all = dijkstra(s.graph, source);
  std::size_t reachable = 0;
  for (std::uint32_t goal = 0; goal < s.graph.nodes(); goal += 97) {
    const AStarResult r = astar(s.graph, source, goal);
    if (!all.reachable(goal)) {
      EXPECT_FALSE(std::isfinite(r.cost));
      EXPECT_TRUE(r.path.empty());
      continue;
    }
    EXPECT_NEAR(r.cost, all.cost[goal], 1e-9 * (1.0 + all.cost[goal])) << "goal " << goal;
    ++reachable;
    ASSERT_FALSE(r.path.empty());
    EXPECT_EQ(r.path.front(), source);
    EXPECT_EQ(r.path.back(), goal);
  }
  EXPECT_GT(reachable, 20u);
  EXPECT_LT(astar(s.graph, source, s.node(at(15, 30))).expanded, s.graph.nodes() / 4);
}

TEST(Dijkstra, AroundAnAbysm) {
  // A pit whose floor is not seen: its rim has fewer than 8 neighbours, so the blocked region is
  // the pit grown by two cells, as for the platform.
  const Scene s(terrain(0, 60, 0, 40, [](int x, int y) {
    if (x >= 25 && x < 35 && y >= 15 && y < 25) return std::vector<mapping::Patch>{};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  }));
  EXPECT_FLOAT_EQ(s.t(24, 20), 0.0f);
  EXPECT_FLOAT_EQ(s.t(23, 20), 0.0f);
  const double expected = octile(23 - 10, 27 - 20) + (36 - 23) * kRes + octile(50 - 36, 27 - 20);
  EXPECT_NEAR(s.dijkstra_cost(at(10, 20), at(50, 20)), expected, 1e-5);
}

}  // namespace
}  // namespace strata::planning
