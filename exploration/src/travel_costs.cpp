#include <strata/exploration/travel_costs.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace strata::exploration {
namespace {

// The traversable patch nearest to (x, y) horizontally whose top is within max_neighbour_dz of z.
std::optional<mapping::PatchRef> start_patch(const mapping::MlsMap& map,
                                             const mapping::TraversabilityMap& traversability,
                                             const Eigen::Vector3d& ground, double radius) {
  const mapping::CellIndex c0 = map.cell_at(ground.x(), ground.y());
  const auto own = mapping::closest_level(map.patches(c0), static_cast<float>(ground.z()),
                                          static_cast<float>(map.params().max_neighbour_dz));
  if (own) {
    const auto t = traversability.value({c0, *own});
    if (t && *t > 0.0f) return mapping::PatchRef{c0, *own};
  }
  const int r = static_cast<int>(std::ceil(radius / map.resolution()));
  std::optional<mapping::PatchRef> best;
  double best_d2 = radius * radius;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const mapping::CellIndex c{c0.x + dx, c0.y + dy};
      const Eigen::Vector2d xy = map.cell_center(c) - ground.head<2>();
      const double d2 = xy.squaredNorm();
      if (d2 > best_d2) continue;
      const mapping::PatchRange patches = map.patches(c);
      for (int i = 0; i < patches.size(); ++i) {
        if (std::abs(patches[i].mean - ground.z()) > map.params().max_neighbour_dz) continue;
        const auto t = traversability.value({c, i});
        if (!t || *t <= 0.0f) continue;
        best_d2 = d2;
        best = mapping::PatchRef{c, i};
      }
    }
  }
  return best;
}

}  // namespace

std::string validate(const TravelParams& p) {
  const std::string cost = planning::validate(p.cost);
  if (!cost.empty()) return "cost." + cost;
  if (!(p.start_search_radius >= 0.0) || !std::isfinite(p.start_search_radius)) {
    return "start_search_radius must be >= 0 m, got " + std::to_string(p.start_search_radius);
  }
  return {};
}

TravelCosts::TravelCosts(planning::PatchGraph graph, planning::DijkstraResult result, int tile_log2)
    : graph_(std::move(graph)), result_(std::move(result)), tile_log2_(tile_log2) {}

mapping::PatchRef TravelCosts::start() const { return graph_.index.refs[result_.source]; }

std::optional<double> TravelCosts::cost(const mapping::PatchRef& ref) const {
  const auto node = graph_.node(ref, tile_log2_);
  if (!node || !result_.reachable(*node)) return std::nullopt;
  return result_.cost[*node];
}

std::vector<mapping::PatchRef> TravelCosts::path(const mapping::PatchRef& ref) const {
  std::vector<mapping::PatchRef> out;
  const auto node = graph_.node(ref, tile_log2_);
  if (!node) return out;
  for (const std::uint32_t n : planning::extract_path(result_, *node)) out.push_back(graph_.index.refs[n]);
  return out;
}

std::size_t TravelCosts::reachable_count() const {
  std::size_t n = 0;
  for (const double c : result_.cost) n += c < planning::DijkstraResult::kUnreachable;
  return n;
}

std::optional<TravelCosts> compute_travel_costs(const mapping::MlsMap& map,
                                                const mapping::TraversabilityMap& traversability,
                                                const Eigen::Vector3d& ground, const TravelParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("compute_travel_costs: " + problem);
  const auto start = start_patch(map, traversability, ground, params.start_search_radius);
  if (!start) return std::nullopt;
  planning::PatchGraph graph = planning::build_patch_graph(map, traversability, params.cost);
  const auto node = graph.node(*start, map.tile_log2());
  if (!node) return std::nullopt;
  planning::DijkstraResult result = planning::dijkstra(graph, *node);
  return TravelCosts(std::move(graph), std::move(result), map.tile_log2());
}

}  // namespace strata::exploration
