#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/raycast.hpp>

#include "ray_walk.hpp"

namespace strata::mapping {
namespace {

using detail::clip_axis;
using detail::leaves_box;

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::string validate(const RaycastParams& p) {
  if (!(p.max_range > 0.0) || !std::isfinite(p.max_range)) {
    return "max_range must be a finite value > 0 m, got " + std::to_string(p.max_range);
  }
  if (!(p.horizontal_thickness >= 0.0) || !std::isfinite(p.horizontal_thickness)) {
    return "horizontal_thickness must be >= 0 m, got " + std::to_string(p.horizontal_thickness);
  }
  if (!(p.vertical_foot >= 0.0) || !std::isfinite(p.vertical_foot)) {
    return "vertical_foot must be >= 0 m, got " + std::to_string(p.vertical_foot);
  }
  return {};
}

RaycastResult raycast(const MlsMap& map, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction, const RaycastParams& params,
                      std::vector<CellIndex>* unknown) {
  const double norm = direction.norm();
  if (!origin.allFinite() || !(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("raycast: origin must be finite and direction non-zero");
  }
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("raycast: " + problem);

  const Eigen::Vector3d d = direction / norm;
  const double range = params.max_range;
  // The walk converts both ends to cell indices: both must lie inside the map's range.
  const Eigen::Vector3d end = origin + d * range;
  if (!in_range(map, origin.x(), origin.y()) || !in_range(map, end.x(), end.y())) {
    check_in_range(map, origin, "the origin", "raycast");
    check_in_range(map, end, "the ray's end at max_range", "raycast");
  }
  const double res = map.resolution();
  const double inv_res = 1.0 / res;
  const float thickness = static_cast<float>(params.horizontal_thickness);
  const float foot = static_cast<float>(params.vertical_foot);
  const int log2 = map.tile_log2();
  const std::int32_t mask = (1 << log2) - 1;

  RaycastResult result;
  const auto tb = map.tile_bounds();
  const auto hb = map.height_bounds();

  // Cell walk set-up (t is the distance along the 3D ray).
  const double gx = origin.x() * inv_res, gy = origin.y() * inv_res;
  auto ix = static_cast<std::int32_t>(std::floor(gx));
  auto iy = static_cast<std::int32_t>(std::floor(gy));
  const auto ex = static_cast<std::int32_t>(std::floor((origin.x() + d.x() * range) * inv_res));
  const auto ey = static_cast<std::int32_t>(std::floor((origin.y() + d.y() * range) * inv_res));
  const std::int32_t step_x = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0);
  const std::int32_t step_y = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  const double delta_x = step_x ? res / std::abs(d.x()) : kInf;
  const double delta_y = step_y ? res / std::abs(d.y()) : kInf;
  double next_x = step_x > 0 ? (ix + 1 - gx) * delta_x : (step_x < 0 ? (gx - ix) * delta_x : kInf);
  double next_y = step_y > 0 ? (iy + 1 - gy) * delta_y : (step_y < 0 ? (gy - iy) * delta_y : kInf);

  // Where the ray is over the allocated tiles at all: outside, every cell is unknown.
  std::int32_t bx0 = 1, bx1 = 0, by0 = 1, by1 = 0;  // empty box
  double box_exit = -kInf;
  if (tb) {
    const std::int32_t s = map.tile_size();
    bx0 = tb->min.x * s;
    bx1 = (tb->max.x + 1) * s - 1;
    by0 = tb->min.y * s;
    by1 = (tb->max.y + 1) * s - 1;
    double enter = 0.0, exit = range;
    clip_axis(origin.x(), d.x(), bx0 * res, (bx1 + 1) * res, enter, exit);
    clip_axis(origin.y(), d.y(), by0 * res, (by1 + 1) * res, enter, exit);
    box_exit = enter <= exit ? exit : -kInf;
  }
  const float top_bound = hb ? hb->second : -INFINITY;
  const float bottom_bound = hb ? hb->first - thickness - foot : INFINITY;

  const Tile* tile = nullptr;
  std::int32_t tile_x = std::numeric_limits<std::int32_t>::min(), tile_y = tile_x;
  double t0 = 0.0;
  for (;;) {
    double t1 = std::min(next_x, next_y);
    const bool last = t1 >= range;
    if (last) t1 = range;
    ++result.cells_visited;

    PatchRange patches;
    if (ix >= bx0 && ix <= bx1 && iy >= by0 && iy <= by1) {
      const std::int32_t tx = ix >> log2, ty = iy >> log2;
      if (tx != tile_x || ty != tile_y) {
        tile = map.find_tile({tx, ty});
        tile_x = tx;
        tile_y = ty;
      }
      if (tile) patches = tile->patches(((iy & mask) << log2) | (ix & mask));
    }

    if (patches.empty()) {
      ++result.unknown_cells;
      if (unknown) unknown->push_back({ix, iy});
    } else {
      const double z0 = origin.z() + d.z() * t0, z1 = origin.z() + d.z() * t1;
      const float lo = static_cast<float>(std::min(z0, z1));
      const float hi = static_cast<float>(std::max(z0, z1));
      double best = kInf;
      int best_i = -1;
      for (int i = 0; i < patches.size(); ++i) {
        const Patch& p = patches[i];
        const float top = p.mean;
        const float bottom = detail::solid_bottom(p, i == 0, thickness, foot);
        if (hi < bottom || lo > top) continue;
        double th;
        if (z0 >= bottom && z0 <= top) {
          th = t0;  // enters the cell inside the patch (hits its side)
        } else if (z0 > top) {
          th = (top - origin.z()) / d.z();  // comes down onto the top
        } else {
          th = (bottom - origin.z()) / d.z();  // comes up against the underside
        }
        if (th < best) {
          best = th;
          best_i = i;
        }
      }
      if (best_i >= 0) {
        result.hit = RayHit{{ix, iy}, best_i, std::clamp(best, t0, t1)};
        return result;
      }
    }
    if (last) break;

    const bool along_x = next_x < next_y;  // the next step's axis
    if (!unknown && leaves_box(ix, iy, along_x, step_x, step_y, bx0, bx1, by0, by1, box_exit)) {
      // Past the map for good: the remaining cells of the walk are all unknown.
      if (params.count_unknown) {
        result.unknown_cells += static_cast<std::uint32_t>(std::abs(ex - ix) + std::abs(ey - iy));
      }
      break;
    }
    if (!params.count_unknown) {
      const double z1 = origin.z() + d.z() * t1;
      if ((d.z() >= 0 && z1 > top_bound) || (d.z() <= 0 && z1 < bottom_bound)) break;
    }
    if (along_x) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
    t0 = t1;
  }
  return result;
}

}  // namespace strata::mapping
