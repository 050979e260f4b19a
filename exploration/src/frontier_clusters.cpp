#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <strata/exploration/frontier_clusters.hpp>
#include <unordered_map>

namespace strata::exploration {
namespace {

std::uint64_t cell_key(mapping::CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

}  // namespace

double frontier_view_height(const mapping::MlsMap& map, const ExplorationLayer& layer,
                            const mapping::PatchRef& ref) {
  const mapping::Patch& patch = map.patches(ref.cell)[ref.index];
  const double top = patch.mean;
  if (!patch.is_vertical()) return top;  // a surface: looked at where it is
  double view = top;
  for (const auto& nb : mapping::neighbours8(map, ref)) {
    if (!nb || layer.state(*nb) != PatchState::explored) continue;
    const double z = map.patches(nb->cell)[nb->index].mean;
    if (z > top + kViewRaise) view = std::max(view, z);
  }
  return view;
}

std::size_t FrontierClusters::patches() const {
  std::size_t n = 0;
  for (const auto& c : clusters) n += c.patches.size();
  return n;
}

FrontierClusters cluster_frontiers(const mapping::MlsMap& map, const ExplorationLayer& layer,
                                   const FrontierParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("cluster_frontiers: " + problem);
  const std::vector<mapping::PatchRef> frontier = layer.frontier_patches();
  const auto n = static_cast<std::uint32_t>(frontier.size());

  // Patches of one cell are consecutive in `frontier`: each cell maps to its run.
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> runs;
  runs.reserve(frontier.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    auto [it, inserted] = runs.try_emplace(cell_key(frontier[i].cell), i, 0u);
    ++it->second.second;
  }
  auto id_of = [&](const mapping::PatchRef& r) -> std::int64_t {
    const auto it = runs.find(cell_key(r.cell));
    if (it == runs.end()) return -1;
    for (std::uint32_t k = 0; k < it->second.second; ++k) {
      if (frontier[it->second.first + k].index == r.index) return it->second.first + k;
    }
    return -1;
  };

  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    for (const auto& nb : mapping::neighbours8(map, frontier[i])) {
      if (!nb) continue;
      const std::int64_t j = id_of(*nb);
      if (j < 0) continue;
      const std::uint32_t a = find(i), b = find(static_cast<std::uint32_t>(j));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }

  // Roots are the smallest member, so clusters come out in the order of their first patch.
  std::vector<std::int64_t> cluster_of_root(n, -1);
  std::vector<FrontierCluster> all;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t r = find(i);
    if (cluster_of_root[r] < 0) {
      cluster_of_root[r] = static_cast<std::int64_t>(all.size());
      all.emplace_back();
    }
    FrontierCluster& c = all[static_cast<std::size_t>(cluster_of_root[r])];
    c.patches.push_back(frontier[i]);
    const Eigen::Vector2d xy = map.cell_center(frontier[i].cell);
    c.centroid +=
        Eigen::Vector3d(xy.x(), xy.y(), map.patches(frontier[i].cell)[frontier[i].index].mean);
  }
  FrontierClusters out;
  for (FrontierCluster& c : all) {
    if (static_cast<int>(c.patches.size()) < params.min_frontier_cluster) {
      ++out.dropped_clusters;
      out.dropped_patches += c.patches.size();
      continue;
    }
    c.centroid /= static_cast<double>(c.patches.size());
    out.clusters.push_back(std::move(c));
  }
  std::stable_sort(out.clusters.begin(), out.clusters.end(),
                   [](const FrontierCluster& a, const FrontierCluster& b) {
                     return a.patches.size() > b.patches.size();
                   });
  return out;
}

}  // namespace strata::exploration
