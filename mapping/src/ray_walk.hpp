#pragma once
// What raycast() and RaycastGrid::cast() share of their cell walk, so that both decide alike.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <strata/mapping/patch.hpp>
#include <utility>

namespace strata::mapping::detail {

/// Lowest height at which a ray meets patch `p`, the `lowest` of its cell: every patch is solid
/// from `thickness` below the lowest point measured on it up to its top. A horizontal patch is so
/// a slab; a wall reaches as far below its lowest measured point, so that a ray skimming the
/// floor cannot slip under the wall's foot (between the floor's slab and the wall's bottom, both
/// measured with noise). The lowest patch of a cell, when vertical, reaches `foot` further down
/// (RaycastParams::vertical_foot).
inline float solid_bottom(const Patch& p, bool lowest, float thickness, float foot) {
  return p.bottom() - thickness - (lowest && p.is_vertical() ? foot : 0.0f);
}

/// Parameter interval [enter, exit] in which the 2D ray o + t d lies inside [lo, hi] on one axis.
inline void clip_axis(double o, double d, double lo, double hi, double& enter, double& exit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (d == 0.0) {
    if (o < lo || o > hi) {
      enter = kInf;
      exit = -kInf;
    }
    return;
  }
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  enter = std::max(enter, a);
  exit = std::min(exit, b);
}

/// Whether the walk is past the map's tiles for good once it steps from cell (ix, iy) along x
/// (`along_x`) or y: the next cell lies beyond the box of cells [bx0, bx1] x [by0, by1] in the
/// direction of travel, or the ray never crosses the box (box_exit = -inf). Decided on the
/// cells, as the walk steps: the time the walk leaves a cell at the box's edge and the box's exit
/// time are the same number computed two ways, so comparing them would be decided by rounding.
inline bool leaves_box(std::int32_t ix, std::int32_t iy, bool along_x, std::int32_t step_x,
                       std::int32_t step_y, std::int32_t bx0, std::int32_t bx1, std::int32_t by0,
                       std::int32_t by1, double box_exit) {
  if (box_exit == -std::numeric_limits<double>::infinity()) return true;
  if (along_x) {
    const std::int32_t x = ix + step_x;
    return (step_x > 0 && x > bx1) || (step_x < 0 && x < bx0);
  }
  const std::int32_t y = iy + step_y;
  return (step_y > 0 && y > by1) || (step_y < 0 && y < by0);
}

}  // namespace strata::mapping::detail
