#include <cmath>
#include <strata/mapping/mls_params.hpp>

namespace strata::mapping {

std::string validate(const MlsParams& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.resolution) || p.resolution < 1e-3 || p.resolution > 100.0) {
    return "resolution must be in [0.001, 100] m, got " + std::to_string(p.resolution);
  }
  if (p.tile_size < 8 || p.tile_size > 1024 || (p.tile_size & (p.tile_size - 1)) != 0) {
    return "tile_size must be a power of two in [8, 1024], got " + std::to_string(p.tile_size);
  }
  if (!positive(p.gap)) return "gap must be > 0 m, got " + std::to_string(p.gap);
  if (!positive(p.vertical_threshold)) {
    return "vertical_threshold must be > 0 m, got " + std::to_string(p.vertical_threshold);
  }
  if (!positive(p.max_neighbour_dz)) {
    return "max_neighbour_dz must be > 0 m, got " + std::to_string(p.max_neighbour_dz);
  }
  return {};
}

}  // namespace strata::mapping
