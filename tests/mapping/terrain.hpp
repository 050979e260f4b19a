#pragma once
// Analytic MLS maps built patch by patch: the terrains of the traversability and planning tests.

#include <functional>
#include <strata/mapping/mls_map.hpp>
#include <vector>

namespace strata::mapping::test {

/// A horizontal patch at height z.
inline Patch surface_patch(float z) {
  Patch p;
  p.mean = z;
  p.variance = 1e-4f;
  p.count = 10;
  return p;
}

/// A vertical patch covering [bottom, top].
inline Patch wall_patch(float bottom, float top) {
  Patch p = surface_patch(top);
  p.depth = top - bottom;
  p.set_vertical(true);
  return p;
}

/// Cells x in [x0, x1), y in [y0, y1) (cell indices) get the patches `cell(x, y)` returns
/// (sorted by height; empty: unknown cell).
inline MlsMap terrain(int x0, int x1, int y0, int y1,
                      const std::function<std::vector<Patch>(int, int)>& cell,
                      const MlsParams& params = {}) {
  MlsMap map(params);
  for (int x = x0; x < x1; ++x) {
    for (int y = y0; y < y1; ++y) {
      const std::vector<Patch> patches = cell(x, y);
      if (patches.empty()) continue;
      map.set_patches({x, y}, patches.data(), static_cast<int>(patches.size()));
    }
  }
  return map;
}

/// Height of cell centre x (cell index) on a ramp rising along +x at `degrees` from cell x0.
inline float ramp_height(int x, int x0, double degrees, double resolution = 0.1) {
  return static_cast<float>(std::max(0, x - x0) * resolution * std::tan(degrees * M_PI / 180.0));
}

}  // namespace strata::mapping::test
