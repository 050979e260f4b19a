#pragma once
/// @file Connected components of a pose graph, and an initial guess from a spanning tree.

#include <cstddef>
#include <strata/estimation/pose_graph.hpp>
#include <vector>

namespace strata::estimation {

/// Connected components of the graph's nodes (edges taken as undirected).
struct GraphComponents {
  std::vector<int> component_of;     ///< Per node index: its component, numbered from 0.
  std::vector<std::size_t> root_of;  ///< Per component: its first node index (the gauge node).
  std::size_t count() const { return root_of.size(); }
};

/// Union-find over the edges. Components are numbered in the order of their first node.
GraphComponents connected_components(const PoseGraph& graph);

/// Poses of all nodes composed along a breadth-first spanning tree of the edges, from the first
/// node of each component (which keeps its pose): T_world_j = T_world_i * T_ij along an edge
/// i -> j, T_world_i = T_world_j * T_ij^-1 against it. Breadth-first keeps the chains short, so
/// errors compound over as few edges as possible.
/// @throws std::invalid_argument if validate(graph) fails.
std::vector<Eigen::Isometry3d> spanning_tree_guess(const PoseGraph& graph);

}  // namespace strata::estimation
