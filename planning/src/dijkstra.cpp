#include <strata/planning/dijkstra.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "indexed_heap.hpp"

namespace strata::planning {

DijkstraResult dijkstra(const PatchGraph& graph, std::uint32_t source) {
  const std::size_t n = graph.nodes();
  if (source >= n) {
    throw std::out_of_range("dijkstra: source " + std::to_string(source) + " outside the graph of " +
                            std::to_string(n) + " nodes");
  }
  DijkstraResult r;
  r.source = source;
  r.cost.assign(n, DijkstraResult::kUnreachable);
  r.parent.assign(n, -1);
  detail::IndexedHeap open(n);
  r.cost[source] = 0.0;
  open.push_or_decrease(source, 0.0);
  while (!open.empty()) {
    const auto [c, u] = open.pop();
    for (std::uint32_t e = graph.edge_begin[u]; e < graph.edge_begin[u + 1]; ++e) {
      const std::uint32_t v = graph.edge_target[e];
      const double nc = c + graph.edge_cost[e];
      if (nc < r.cost[v]) {
        r.cost[v] = nc;
        r.parent[v] = static_cast<std::int32_t>(u);
        open.push_or_decrease(v, nc);
      }
    }
  }
  return r;
}

AStarResult astar(const PatchGraph& graph, std::uint32_t source, std::uint32_t goal) {
  const std::size_t n = graph.nodes();
  if (source >= n || goal >= n) {
    throw std::out_of_range("astar: node outside the graph of " + std::to_string(n) + " nodes");
  }
  // Every step costs at least its 3D length, so the straight distance never overestimates.
  const Eigen::Vector3f target = graph.centre[goal];
  auto h = [&](std::uint32_t v) { return static_cast<double>((graph.centre[v] - target).norm()) * (1.0 - 1e-6); };
  std::vector<double> g(n, DijkstraResult::kUnreachable);
  std::vector<std::int32_t> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  detail::IndexedHeap open(n);
  g[source] = 0.0;
  open.push_or_decrease(source, h(source));
  AStarResult r;
  while (!open.empty()) {
    const std::uint32_t u = open.pop().second;
    if (u == goal) break;
    closed[u] = 1;
    ++r.expanded;
    for (std::uint32_t e = graph.edge_begin[u]; e < graph.edge_begin[u + 1]; ++e) {
      const std::uint32_t v = graph.edge_target[e];
      if (closed[v]) continue;
      const double nc = g[u] + graph.edge_cost[e];
      if (nc < g[v]) {
        g[v] = nc;
        parent[v] = static_cast<std::int32_t>(u);
        open.push_or_decrease(v, nc + h(v));
      }
    }
  }
  r.cost = g[goal];
  if (r.cost < DijkstraResult::kUnreachable) {
    for (std::int64_t v = goal; v >= 0; v = parent[static_cast<std::size_t>(v)]) {
      r.path.push_back(static_cast<std::uint32_t>(v));
    }
    std::reverse(r.path.begin(), r.path.end());
  }
  return r;
}

std::vector<std::uint32_t> extract_path(const DijkstraResult& result, std::uint32_t goal) {
  std::vector<std::uint32_t> path;
  if (goal >= result.cost.size() || !result.reachable(goal)) return path;
  for (std::int64_t v = goal; v >= 0; v = result.parent[static_cast<std::size_t>(v)]) {
    path.push_back(static_cast<std::uint32_t>(v));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace strata::planning
