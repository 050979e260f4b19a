#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <strata/planning/dijkstra.hpp>
#include <string>
#include <utility>

#include "indexed_heap.hpp"

namespace strata::planning {
namespace {

// Monotone bucket queue (Dial's algorithm with buckets narrower than the cheapest edge): keys
// within kBuckets buckets of the current one go to a ring of buckets, farther ones (edges with a
// large eq. (1) penalty) to a heap until the ring reaches them.
class BucketQueue {
 public:
  using Entry = std::pair<double, std::uint32_t>;
  explicit BucketQueue(double width) : inv_width_(1.0 / width), ring_(kBuckets) {}

  void push(double key, std::uint32_t node) {
    const auto b = static_cast<std::uint64_t>(key * inv_width_);
    if (b < current_ + kBuckets) {
      ring_[b & (kBuckets - 1)].emplace_back(key, node);
      ++in_ring_;
    } else {
      far_.emplace(b, Entry{key, node});
    }
  }

  /// The next non-empty bucket (moved out of the queue), or false when the queue is empty.
  bool next(std::vector<Entry>& out) {
    out.clear();
    for (;;) {
      if (in_ring_ == 0) {
        if (far_.empty()) return false;
        current_ = far_.top().first;
      }
      while (!far_.empty() && far_.top().first < current_ + kBuckets) {
        const auto [b, e] = far_.top();
        far_.pop();
        ring_[b & (kBuckets - 1)].push_back(e);
        ++in_ring_;
      }
      std::vector<Entry>& bucket = ring_[current_ & (kBuckets - 1)];
      ++current_;
      if (bucket.empty()) continue;
      out.swap(bucket);
      in_ring_ -= out.size();
      return true;
    }
  }

 private:
  static constexpr std::uint64_t kBuckets = 1024;
  struct Later {
    bool operator()(const std::pair<std::uint64_t, Entry>& a,
                    const std::pair<std::uint64_t, Entry>& b) const {
      return a.first > b.first;
    }
  };
  double inv_width_;
  std::vector<std::vector<Entry>> ring_;
  std::uint64_t current_ = 0;
  std::size_t in_ring_ = 0;
  std::priority_queue<std::pair<std::uint64_t, Entry>, std::vector<std::pair<std::uint64_t, Entry>>,
                      Later>
      far_;
};

}  // namespace

DijkstraResult dijkstra(const PatchGraph& graph, std::uint32_t source) {
  const std::size_t n = graph.nodes();
  if (source >= n) {
    throw std::out_of_range("dijkstra: source " + std::to_string(source) +
                            " outside the graph of " + std::to_string(n) + " nodes");
  }
  DijkstraResult r;
  r.source = source;
  r.cost.assign(n, DijkstraResult::kUnreachable);
  r.parent.assign(n, -1);
  r.cost[source] = 0.0;
  r.settled = 1;
  if (!graph.traversable(source)) return r;
  // Every edge joins adjacent cells: it costs at least the cell size, twice the bucket width.
  BucketQueue open(0.5 * graph.resolution);
  open.push(0.0, source);
  std::vector<BucketQueue::Entry> bucket;
  r.settled = 0;
  const std::uint32_t* targets = graph.edge_target.data();
  const float* costs = graph.edge_cost.data();
  while (open.next(bucket)) {
    for (const auto& [c, u] : bucket) {
      if (c > r.cost[u]) continue;  // superseded by a cheaper entry
      ++r.settled;
      const std::size_t e0 = 8 * std::size_t{u};
      for (std::size_t e = e0; e < e0 + 8; ++e) {
        const std::uint32_t v = targets[e];
        if (v == PatchGraph::kNoEdge) continue;
        const double nc = c + costs[e];
        if (nc < r.cost[v]) {
          r.cost[v] = nc;
          r.parent[v] = static_cast<std::int32_t>(u);
          open.push(nc, v);
        }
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
  auto h = [&](std::uint32_t v) {
    return static_cast<double>((graph.centre[v] - target).norm()) * (1.0 - 1e-6);
  };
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
    for (std::size_t e = 8 * std::size_t{u}; e < 8 * std::size_t{u} + 8; ++e) {
      const std::uint32_t v = graph.edge_target[e];
      if (v == PatchGraph::kNoEdge || closed[v]) continue;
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
