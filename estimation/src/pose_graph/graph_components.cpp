#include <numeric>
#include <queue>
#include <stdexcept>
#include <strata/estimation/graph_components.hpp>

namespace strata::estimation {
namespace {

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving
    i = parent[i];
  }
  return i;
}

}  // namespace

GraphComponents connected_components(const PoseGraph& graph) {
  const std::size_t n = graph.nodes.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (const PoseGraphEdge& e : graph.edges) {
    if (e.from >= n || e.to >= n) continue;
    const std::size_t a = find_root(parent, e.from);
    const std::size_t b = find_root(parent, e.to);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the smaller index stays the root
  }
  GraphComponents c;
  c.component_of.assign(n, -1);
  std::vector<int> component_of_root(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = find_root(parent, i);
    if (component_of_root[r] < 0) {
      component_of_root[r] = static_cast<int>(c.root_of.size());
      c.root_of.push_back(i);  // r <= i, and r is seen first, so the root is the first node
    }
    c.component_of[i] = component_of_root[r];
  }
  return c;
}

std::vector<Eigen::Isometry3d> spanning_tree_guess(const PoseGraph& graph) {
  if (const std::string err = validate(graph); !err.empty()) {
    throw std::invalid_argument("spanning_tree_guess: " + err);
  }
  const std::size_t n = graph.nodes.size();
  std::vector<std::vector<std::size_t>> incident(n);
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    incident[graph.edges[k].from].push_back(k);
    incident[graph.edges[k].to].push_back(k);
  }
  std::vector<Eigen::Isometry3d> pose(n, Eigen::Isometry3d::Identity());
  std::vector<bool> seen(n, false);
  for (std::size_t root = 0; root < n; ++root) {
    if (seen[root]) continue;
    seen[root] = true;
    pose[root] = graph.nodes[root].T_world_node;
    std::queue<std::size_t> open;
    open.push(root);
    while (!open.empty()) {
      const std::size_t i = open.front();
      open.pop();
      for (std::size_t k : incident[i]) {
        const PoseGraphEdge& e = graph.edges[k];
        const std::size_t j = e.from == i ? e.to : e.from;
        if (seen[j]) continue;
        seen[j] = true;
        pose[j] = e.from == i ? pose[i] * e.T_from_to : pose[i] * e.T_from_to.inverse();
        open.push(j);
      }
    }
  }
  return pose;
}

}  // namespace strata::estimation
