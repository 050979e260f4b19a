#include <strata/planning/dijkstra.hpp>

#include <algorithm>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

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
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  r.cost[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [c, u] = open.top();
    open.pop();
    if (c > r.cost[u]) continue;  // a stale entry: u was settled cheaper
    for (std::uint32_t e = graph.edge_begin[u]; e < graph.edge_begin[u + 1]; ++e) {
      const std::uint32_t v = graph.edge_target[e];
      const double nc = c + graph.edge_cost[e];
      if (nc < r.cost[v]) {
        r.cost[v] = nc;
        r.parent[v] = static_cast<std::int32_t>(u);
        open.push({nc, v});
      }
    }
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
