#include <strata/planning/patch_graph.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace strata::planning {

namespace {

// Union-find over the edges, then one label per root.
void label_components(PatchGraph& g) {
  const std::size_t n = g.nodes();
  std::vector<std::uint32_t> parent(n);
  for (std::uint32_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (std::uint32_t u = 0; u < n; ++u) {
    for (std::uint32_t e = g.edge_begin[u]; e < g.edge_begin[u + 1]; ++e) {
      const std::uint32_t a = find(u), b = find(g.edge_target[e]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  g.component.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) g.component[i] = find(i);
}

}  // namespace

std::optional<std::uint32_t> PatchGraph::node(const mapping::PatchRef& ref, int tile_log2) const {
  const std::int64_t i = index.find(ref, tile_log2);
  if (i < 0) return std::nullopt;
  return static_cast<std::uint32_t>(i);
}

PatchGraph build_patch_graph(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
                             const CostParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("build_patch_graph: " + problem);
  PatchGraph g;
  g.resolution = map.resolution();
  g.index = mapping::build_patch_index(map);
  const std::size_t n = g.index.size();
  g.traversability.resize(n);
  g.centre.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const mapping::PatchRef ref = g.index.refs[i];
    const auto t = layer.value(ref);
    if (!t) {
      throw std::invalid_argument(
          "build_patch_graph: the traversability layer does not cover the map (compute it for "
          "this map)");
    }
    g.traversability[i] = *t;
    const Eigen::Vector2d c = map.cell_center(ref.cell);
    g.centre[i] = Eigen::Vector3f(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                  map.patches(ref.cell)[ref.index].mean);
  }
  g.edge_begin.assign(n + 1, 0);
  const float max_step = static_cast<float>(params.max_step);
  for (std::size_t i = 0; i < n; ++i) {
    g.edge_begin[i] = static_cast<std::uint32_t>(g.edge_target.size());
    if (g.traversability[i] <= 0.0f) continue;
    for (const std::int32_t j : g.index.neighbours[i]) {
      if (j < 0) continue;
      const auto u = static_cast<std::size_t>(j);
      const float t = g.traversability[u];
      if (t <= 0.0f || std::abs(g.centre[u].z() - g.centre[i].z()) > max_step) continue;
      const double dist = (g.centre[u] - g.centre[i]).cast<double>().norm();
      g.edge_target.push_back(static_cast<std::uint32_t>(u));
      g.edge_cost.push_back(static_cast<float>(step_cost(dist, t, params.penalty_weight)));
    }
  }
  g.edge_begin[n] = static_cast<std::uint32_t>(g.edge_target.size());
  label_components(g);
  return g;
}

}  // namespace strata::planning
