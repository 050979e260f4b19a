#pragma once
/// @file Exact travel costs: the deterministic value iteration of the paper, computed as
/// Dijkstra's algorithm over the patch graph (DESIGN.md 4), and A* between two patches, the
/// reference of the planning tests and the bench.

#include <cstdint>
#include <limits>
#include <strata/planning/patch_graph.hpp>
#include <vector>

namespace strata::planning {

struct DijkstraResult {
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  std::uint32_t source = 0;
  std::vector<double> cost;  ///< Cheapest cost from the source per node id; kUnreachable if none.
  std::vector<std::int32_t> parent;  ///< Previous node on the cheapest path; -1 at the source.
  std::size_t settled = 0;           ///< Nodes reached (the source included).

  bool reachable(std::uint32_t node) const { return cost[node] < kUnreachable; }
};

/// Costs from `source` to all nodes. Every edge costs at least the cell size (it joins adjacent
/// cells), so a bucket queue with buckets half a cell wide settles each bucket's nodes at their
/// exact cost in any order: the result equals a heap-based Dijkstra's (ties may pick another
/// parent of the same cost). A source that is not traversable reaches nothing but itself.
/// @throws std::out_of_range on a source outside the graph.
DijkstraResult dijkstra(const PatchGraph& graph, std::uint32_t source);

/// The cheapest path between two nodes only.
struct AStarResult {
  double cost = DijkstraResult::kUnreachable;  ///< Exactly Dijkstra's cost to the goal.
  std::vector<std::uint32_t> path;             ///< Source to goal; empty when unreachable.
  std::size_t expanded = 0;                    ///< Nodes settled (work done).
};

/// A* with the straight-line distance as heuristic (admissible: a step costs at least its
/// length), so the cost is exactly Dijkstra's while far fewer nodes are settled for most goals.
/// An unreachable goal settles the whole component of the source. The planner never calls it:
/// it is the exact reference for tests and the bench.
/// @throws std::out_of_range on nodes outside the graph.
AStarResult astar(const PatchGraph& graph, std::uint32_t source, std::uint32_t goal);

/// Nodes from the source to `goal`, both included; empty when the goal is unreachable.
std::vector<std::uint32_t> extract_path(const DijkstraResult& result, std::uint32_t goal);

}  // namespace strata::planning
