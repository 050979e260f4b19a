#include <limits>
#include <strata/mapping/map_stats.hpp>

namespace strata::mapping {

MapStats compute_stats(const MlsMap& map) {
  MapStats s;
  s.tiles = map.tile_count();
  s.memory_bytes = map.memory_bytes();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo(kInf, kInf, kInf), hi(-kInf, -kInf, -kInf);
  const double r = map.resolution();
  map.for_each_cell([&](CellIndex c, PatchRange patches) {
    ++s.cells;
    s.multi_level_cells += patches.size() > 1;
    for (const Patch& p : patches) {
      ++s.patches;
      (p.is_vertical() ? s.vertical : s.horizontal)++;
      lo = lo.cwiseMin(Eigen::Vector3d(c.x * r, c.y * r, p.bottom()));
      hi = hi.cwiseMax(Eigen::Vector3d((c.x + 1) * r, (c.y + 1) * r, p.mean));
    }
  });
  if (s.patches > 0) {
    s.min = lo;
    s.max = hi;
  }
  return s;
}

}  // namespace strata::mapping
