#include <cmath>
#include <limits>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/planning/locate.hpp>

namespace strata::planning {

std::optional<mapping::PatchRef> locate_patch(const mapping::MlsMap& map,
                                              const mapping::TraversabilityMap& layer, double x,
                                              double y, std::optional<double> z) {
  mapping::check_in_range(map, {x, y, z.value_or(0.0)}, "the position", "locate_patch");
  const mapping::CellIndex c = map.cell_at(x, y);
  const mapping::PatchRange patches = map.patches(c);
  if (patches.empty()) return std::nullopt;
  if (z) {
    int best = 0;
    for (int i = 1; i < patches.size(); ++i) {
      if (std::abs(patches[i].mean - *z) < std::abs(patches[best].mean - *z)) best = i;
    }
    return mapping::PatchRef{c, best};
  }
  for (int i = 0; i < patches.size(); ++i) {
    const auto t = layer.value({c, i});
    if (t && *t > 0.0f) return mapping::PatchRef{c, i};
  }
  return mapping::PatchRef{c, 0};
}

std::optional<Eigen::Vector3d> nearest_traversable(const mapping::MlsMap& map,
                                                   const mapping::TraversabilityMap& layer,
                                                   double x, double y, double max_radius) {
  mapping::check_in_range(map, {x, y, 0.0}, "the position", "nearest_traversable");
  // The rings must stay inside the map's range too.
  if (!(max_radius >= 0.0) || !in_range(map, std::abs(x) + max_radius, std::abs(y) + max_radius)) {
    throw std::invalid_argument(
        "nearest_traversable: max_radius must be >= 0 m and keep the search inside the map's "
        "range");
  }
  const mapping::CellIndex c = map.cell_at(x, y);
  const int rings = static_cast<int>(std::ceil(max_radius / map.resolution()));
  std::optional<Eigen::Vector3d> best;
  double best_d = std::numeric_limits<double>::infinity();
  // Ring by ring; stop once a ring's nearest possible cell is farther than the best found.
  for (int r = 0; r <= rings; ++r) {
    if ((r - 1) * map.resolution() > best_d) break;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const mapping::CellIndex q{c.x + dx, c.y + dy};
        const mapping::PatchRange patches = map.patches(q);
        for (int i = 0; i < patches.size(); ++i) {
          const auto t = layer.value({q, i});
          if (!t || *t <= 0.0f) continue;
          const Eigen::Vector2d p = map.cell_center(q);
          const double d = std::hypot(p.x() - x, p.y() - y);
          if (d < best_d) {
            best_d = d;
            best = Eigen::Vector3d(p.x(), p.y(), patches[i].mean);
          }
        }
      }
    }
  }
  return best;
}

}  // namespace strata::planning
