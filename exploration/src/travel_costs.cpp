#include <cmath>
#include <limits>
#include <stdexcept>
#include <strata/exploration/travel_costs.hpp>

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

std::optional<double> TravelCosts::cost(const mapping::PatchRef& ref) const {
  const double c = costs_.cost(ref);
  if (!(c < planning::TravelCosts::kUnreachable)) return std::nullopt;
  return c;
}

std::optional<TravelCosts> compute_travel_costs(const mapping::MlsMap& map,
                                                const mapping::TraversabilityMap& traversability,
                                                const Eigen::Vector3d& ground,
                                                const TravelParams& params,
                                                const planning::PatchGraph* graph) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("compute_travel_costs: " + problem);
  const auto start = start_patch(map, traversability, ground, params.start_search_radius);
  if (!start) return std::nullopt;
  if (graph) return TravelCosts(planning::travel_costs(*graph, *start));
  const planning::PatchGraph built = planning::build_patch_graph(map, traversability, params.cost);
  return TravelCosts(planning::travel_costs(built, *start));
}

}  // namespace strata::exploration
