#pragma once
// The analytic terrains of the planning unit tests and their known optima.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <strata/planning/dijkstra.hpp>
#include <strata/planning/locate.hpp>
#include <strata/planning/mls_planner.hpp>

#include "mapping/terrain.hpp"

namespace strata::planning::test {

using mapping::test::surface_patch;
using mapping::test::terrain;
using mapping::test::wall_patch;

constexpr double kRes = 0.1;

/// Octile distance between cells: the 8-connected optimum on open floor [m].
inline double octile(int dx, int dy) {
  const int a = std::abs(dx), b = std::abs(dy);
  return (std::max(a, b) - std::min(a, b)) * kRes + std::min(a, b) * std::sqrt(2.0) * kRes;
}

/// World position of a cell centre standing on height z.
inline Eigen::Vector3d at(int x, int y, double z = 0.0) {
  return {(x + 0.5) * kRes, (y + 0.5) * kRes, z};
}

/// A map with its traversability and graph, ready for Dijkstra and the planner.
struct Scene {
  mapping::MlsMap map;
  mapping::TraversabilityMap layer;
  PatchGraph graph;

  explicit Scene(mapping::MlsMap m)
      : map(std::move(m)),
        layer(mapping::compute_traversability(map)),
        graph(build_patch_graph(map, layer)) {}

  std::uint32_t node(const Eigen::Vector3d& p) const {
    const auto ref = locate_patch(map, layer, p.x(), p.y(), p.z());
    EXPECT_TRUE(ref.has_value());
    return *graph.node(*ref);
  }
  double dijkstra_cost(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return dijkstra(graph, node(a)).cost[node(b)];
  }
  float t(int x, int y, int i = 0) const { return *layer.value({{x, y}, i}); }
};

/// Every segment of an exact plan is one the robot can drive (the planner's own check: footprint
/// at every cell, steps within the limit, room to turn at the waypoints), every waypoint stands
/// on a traversable patch, and the cost is within 10 % of the Dijkstra optimum between the ends
/// (any-angle paths may cost up to 8 % less than 8-connected ones).
inline void expect_valid_and_near_optimal(const Scene& s, MlsPlanner& planner, const PlanResult& r,
                                          const Eigen::Vector3d& start,
                                          const Eigen::Vector3d& goal) {
  ASSERT_EQ(r.status, PlanStatus::exact) << to_string(r.status) << ": " << r.message;
  ASSERT_GE(r.waypoints.size(), 2u);
  EXPECT_TRUE(planner.check_path(r.waypoints).valid) << planner.check_path(r.waypoints).reason;
  for (const auto& w : r.waypoints) {
    const auto ref = locate_patch(s.map, s.layer, w.x(), w.y(), w.z());
    ASSERT_TRUE(ref);
    EXPECT_GT(*s.layer.value(*ref), 0.0f);
  }
  const double optimum = s.dijkstra_cost(start, goal);
  EXPECT_LE(r.cost, 1.10 * optimum) << "OMPL " << r.cost << " vs Dijkstra " << optimum;
  EXPECT_GE(r.cost, 0.90 * optimum) << "OMPL " << r.cost << " vs Dijkstra " << optimum;
}

}  // namespace strata::planning::test
