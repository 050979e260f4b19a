#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/raycast_grid.hpp>

#include "ray_walk.hpp"

namespace strata::mapping {
namespace {

using detail::clip_axis;
using detail::leaves_box;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoStep = 1e300;
// Margin of the per-tile skip test [m]: far above the rounding of the per-cell heights, far below
// anything a patch test could distinguish.
constexpr double kSkipMargin = 1e-4;

}  // namespace

RaycastGrid::RaycastGrid(const MlsMap& map, const RaycastParams& params)
    : map_(&map), params_(params), revision_(map.revision()), height_bounds_(map.height_bounds()) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("RaycastGrid: " + problem);
  const auto bounds = map.tile_bounds();
  if (!bounds) return;
  tile_x0_ = bounds->min.x;
  tile_y0_ = bounds->min.y;
  tiles_x_ = bounds->max.x - bounds->min.x + 1;
  tiles_y_ = bounds->max.y - bounds->min.y + 1;
  std::vector<TileIndex> order;
  map.for_each_tile([&](TileIndex t, const Tile&) { order.push_back(t); });
  std::sort(order.begin(), order.end(),
            [](TileIndex a, TileIndex b) { return tile_key(a) < tile_key(b); });
  infos_.resize(order.size());
  const int cells = 1 << (2 * map.tile_log2());
  const auto thickness = static_cast<float>(params_.horizontal_thickness);
  const auto foot = static_cast<float>(params_.vertical_foot);
  std::uint32_t next_id = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    TileInfo& ti = infos_[i];
    ti.tile = map.find_tile(order[i]);
    ti.id_base = next_id;
    ti.first.resize(static_cast<std::size_t>(cells) + 1);
    const int size = 1 << map.tile_log2();
    const int blocks_per_side = size >> kBlockLog2;
    ti.blocks.assign(static_cast<std::size_t>(blocks_per_side * blocks_per_side), Block{});
    ti.empty.assign((static_cast<std::size_t>(cells) + 63) / 64, 0);
    ti.spans.assign(static_cast<std::size_t>(cells), CellSpan{});
    std::uint32_t n = 0;
    for (int c = 0; c < cells; ++c) {
      ti.first[static_cast<std::size_t>(c)] = n;
      const PatchRange r = ti.tile->patches(c);
      n += static_cast<std::uint32_t>(r.size());
      const int bx = (c & (size - 1)) >> kBlockLog2, by = (c >> map.tile_log2()) >> kBlockLog2;
      Block& b = ti.blocks[static_cast<std::size_t>(by * blocks_per_side + bx)];
      if (r.empty()) {
        ++b.empty;
        b.empty_bits |= std::uint64_t{1} << ((((c >> map.tile_log2()) & 7) << 3) | (c & 7));
        ti.empty[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
        continue;
      }
      b.max_top = std::max(b.max_top, r[r.size() - 1].mean);
      CellSpan& span = ti.spans[static_cast<std::size_t>(c)];
      // As the cell walk tests a patch (raycast.cpp), so that a ray clear of the span is clear
      // of every patch in the cell. The lowest patch has the lowest solid bottom.
      span.top = r[r.size() - 1].mean;
      span.bottom = detail::solid_bottom(r[0], true, thickness, foot);
      b.min_bottom = std::min(b.min_bottom, span.bottom);
    }
    ti.first[static_cast<std::size_t>(cells)] = n;
    next_id += n;
  }
  patch_count_ = next_id;
  table_.assign(static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_), nullptr);
  for (std::size_t i = 0; i < order.size(); ++i) {
    table_[static_cast<std::size_t>(order[i].y - tile_y0_) * static_cast<std::size_t>(tiles_x_) +
           static_cast<std::size_t>(order[i].x - tile_x0_)] = &infos_[i];
  }
}

std::int64_t RaycastGrid::patch_id(CellIndex cell, int index) const {
  const int log2 = map_->tile_log2();
  const TileInfo* ti = info(cell.x >> log2, cell.y >> log2);
  if (!ti || index < 0) return -1;
  const auto local = static_cast<std::size_t>(map_->local_index(cell));
  const std::uint32_t k = ti->first[local] + static_cast<std::uint32_t>(index);
  if (k >= ti->first[local + 1]) return -1;
  return static_cast<std::int64_t>(ti->id_base) + k;
}

PatchRange RaycastGrid::patches(CellIndex cell) const {
  const int log2 = map_->tile_log2();
  const TileInfo* ti = info(cell.x >> log2, cell.y >> log2);
  return ti ? ti->tile->patches(map_->local_index(cell)) : PatchRange{};
}

RaycastResult RaycastGrid::cast(const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& direction) const {
  return cast(origin, direction, params_.max_range, params_.max_range);
}

RaycastResult RaycastGrid::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double max_range) const {
  return cast(origin, direction, max_range, max_range);
}

namespace {

// How a block is walked.
enum class Mode : std::uint8_t {
  test,        // patches may be hit: step cell by cell, testing them (raycast's body)
  empty_only,  // nothing can be hit, some cells are empty: step, counting the empty ones
  none,        // nothing can be hit, no cell is empty: jump, counting nothing
  all_empty,   // no patch at all: jump, counting every cell
};

// Crossing times in the cell-by-cell walks as fixed-point integers, 2^44 units per metre
// (0.06 pm): a step is then an integer compare and conditional adds, where doubles put a
// compare, a conversion, a multiply and an add (about 17 cycles) between one step and the next.
// Times are clamped to +-2^17 m, far beyond any range, so that no sum overflows.
constexpr double kFixedScale = 17592186044416.0;  // 2^44
constexpr double kFixedLimit = 131072.0;          // 2^17 m
std::int64_t to_fixed(double t) {
  return static_cast<std::int64_t>(std::clamp(t, -kFixedLimit, kFixedLimit) * kFixedScale);
}
double from_fixed(std::int64_t f) { return static_cast<double>(f) * (1.0 / kFixedScale); }

// Crossings k = 0, 1, ... at times next + k delta before T (strictly when `strict`), at most cap;
// inv_delta = 1 / delta.
std::int64_t crossings_before(double next, double inv_delta, double T, bool strict,
                              std::int64_t cap) {
  if (next > T || (strict && next == T) || cap <= 0) return 0;
  const double q = (T - next) * inv_delta;
  std::int64_t k = static_cast<std::int64_t>(std::floor(q)) + 1;
  if (strict && std::floor(q) == q) --k;
  return std::clamp<std::int64_t>(k, 0, cap);
}

}  // namespace

RaycastResult RaycastGrid::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double range, double unknown_range) const {
  const double norm = direction.norm();
  if (!origin.allFinite() || !(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("RaycastGrid::cast: origin must be finite and direction non-zero");
  }
  return walk(origin, direction / norm, range, unknown_range);
}

RaycastResult RaycastGrid::cast_unit(const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double range,
                                     double unknown_range) const {
  // No square root: nothing waits for this test but its branch.
  if (!origin.allFinite() || !(std::abs(direction.squaredNorm() - 1.0) <= 2e-6)) {
    throw std::invalid_argument(
        "RaycastGrid::cast_unit: origin must be finite and direction of unit length");
  }
  return walk(origin, direction, range, unknown_range);
}

// The walk of raycast() (raycast.cpp), block by block: blocks where nothing can be hit and that
// are wholly known or wholly unknown are jumped over (a monotone 4-connected walk from cell a to
// cell b crosses |b.x - a.x| + |b.y - a.y| + 1 cells), the others are stepped through cell by
// cell, testing patches only where the ray's heights reach them. `d` has unit length.
RaycastResult RaycastGrid::walk(const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                                double range, double unknown_range) const {
  // The walk converts both ends to cell indices: both must lie inside the map's range.
  const Eigen::Vector3d end = origin + d * range;
  if (!in_range(*map_, origin.x(), origin.y()) || !in_range(*map_, end.x(), end.y())) {
    check_in_range(*map_, origin, "the origin", "RaycastGrid::cast");
    check_in_range(*map_, end, "the ray's end at its range", "RaycastGrid::cast");
  }
  const double res = map_->resolution();
  const double inv_res = 1.0 / res;
  const float thickness = static_cast<float>(params_.horizontal_thickness);
  const float foot = static_cast<float>(params_.vertical_foot);
  const bool count_unknown = params_.count_unknown;
  const int log2 = map_->tile_log2();
  const std::int32_t mask = (1 << log2) - 1;
  const std::int32_t s = 1 << log2;
  const int blocks_per_side = s >> kBlockLog2;
  constexpr std::int32_t kB = 1 << kBlockLog2;

  RaycastResult result;
  std::uint32_t unknown = 0, visited = 0;
  const auto& hb = height_bounds_;

  const double gx = origin.x() * inv_res, gy = origin.y() * inv_res;
  auto ix = static_cast<std::int32_t>(std::floor(gx));
  auto iy = static_cast<std::int32_t>(std::floor(gy));
  // Unknown cells count in the cells entered before count_end; after it (count_unknown on) the
  // walk only looks for a hit. With count_unknown off they count until the walk ends, as in
  // raycast(). (ex, ey): the cell at count_end.
  const double count_end = count_unknown ? std::min(range, unknown_range) : range;
  const auto ex = static_cast<std::int32_t>(std::floor((origin.x() + d.x() * count_end) * inv_res));
  const auto ey = static_cast<std::int32_t>(std::floor((origin.y() + d.y() * count_end) * inv_res));
  const std::int32_t step_x = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0);
  const std::int32_t step_y = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  // A far but finite time for an axis the ray does not step along, so that the branch-free step
  // below can multiply by 0 (raycast() uses infinity there; both compare the same).
  const double delta_x = step_x ? res / std::abs(d.x()) : kNoStep;
  const double delta_y = step_y ? res / std::abs(d.y()) : kNoStep;
  const double inv_delta_x = std::abs(d.x()) * inv_res, inv_delta_y = std::abs(d.y()) * inv_res;
  double next_x =
      step_x > 0 ? (ix + 1 - gx) * delta_x : (step_x < 0 ? (gx - ix) * delta_x : kNoStep);
  double next_y =
      step_y > 0 ? (iy + 1 - gy) * delta_y : (step_y < 0 ? (gy - iy) * delta_y : kNoStep);

  double box_exit = -kInf;
  // The box of the tiles' cells (empty without tiles).
  std::int32_t bx0 = 1, bx1 = 0, by0 = 1, by1 = 0;
  if (!infos_.empty()) {
    bx0 = tile_x0_ * s;
    bx1 = (tile_x0_ + tiles_x_) * s - 1;
    by0 = tile_y0_ * s;
    by1 = (tile_y0_ + tiles_y_) * s - 1;
    double enter = 0.0, exit = range;
    clip_axis(origin.x(), d.x(), tile_x0_ * s * res, (tile_x0_ + tiles_x_) * s * res, enter, exit);
    clip_axis(origin.y(), d.y(), tile_y0_ * s * res, (tile_y0_ + tiles_y_) * s * res, enter, exit);
    box_exit = enter <= exit ? exit : -kInf;
  }
  const float top_bound = hb ? hb->second : -INFINITY;
  const float bottom_bound = hb ? hb->first - thickness - foot : INFINITY;
  const std::int64_t kNever = std::numeric_limits<std::int32_t>::max();

  const TileInfo* tile = nullptr;
  std::int32_t tile_ix = std::numeric_limits<std::int32_t>::min(), tile_iy = tile_ix;
  double t0 = 0.0;
  for (;;) {
    // Entering a block: how the ray leaves it, and how it is walked.
    const std::int32_t bx = ix >> kBlockLog2, by = iy >> kBlockLog2;
    const std::int64_t nx =
        step_x > 0 ? bx * kB + kB - ix : (step_x < 0 ? ix - bx * kB + 1 : kNever);
    const std::int64_t ny =
        step_y > 0 ? by * kB + kB - iy : (step_y < 0 ? iy - by * kB + 1 : kNever);
    const double tx = step_x ? next_x + static_cast<double>(nx - 1) * delta_x : kInf;
    const double ty = step_y ? next_y + static_cast<double>(ny - 1) * delta_y : kInf;
    if ((ix >> log2) != tile_ix || (iy >> log2) != tile_iy) {
      tile_ix = ix >> log2;
      tile_iy = iy >> log2;
      tile = info(tile_ix, tile_iy);
    }
    Mode mode = Mode::all_empty;
    const Block* block = nullptr;
    if (tile) {
      block = &tile->blocks[static_cast<std::size_t>(((iy & mask) >> kBlockLog2) * blocks_per_side +
                                                     ((ix & mask) >> kBlockLog2))];
      const Block& b = *block;
      if (b.empty != kB * kB) {
        const double za = origin.z() + d.z() * t0;
        const double zb = origin.z() + d.z() * std::min(std::max(std::min(tx, ty), t0), range);
        const double lo = std::min(za, zb), hi = std::max(za, zb);
        const bool clear = lo > b.max_top + kSkipMargin || hi < b.min_bottom - kSkipMargin;
        // Past counting, a block nothing in it can be hit in is jumped whatever its empty cells.
        const bool past_counting = count_unknown && t0 >= count_end;
        mode =
            !clear ? Mode::test : (b.empty == 0 || past_counting ? Mode::none : Mode::empty_only);
      }
    }

    if (count_unknown && (mode == Mode::none || mode == Mode::all_empty)) {
      // Jump to the block's last cell on the ray; the next step leaves the block.
      const bool counting = t0 < count_end;
      const double t_leave = std::min(tx, ty);
      const bool ends = t_leave >= range;
      const bool via_x = tx < ty;  // on a tie the walk steps y first
      std::int64_t kx, ky;
      if (ends) {
        kx = crossings_before(next_x, inv_delta_x, range, true, nx - 1);
        ky = crossings_before(next_y, inv_delta_y, range, true, ny - 1);
      } else if (via_x) {
        kx = nx - 1;
        ky = crossings_before(next_y, inv_delta_y, tx, false, ny - 1);
      } else {
        ky = ny - 1;
        kx = crossings_before(next_x, inv_delta_x, ty, true, nx - 1);
      }
      const auto cells = static_cast<std::uint32_t>(1 + kx + ky);
      visited += cells;
      if (mode == Mode::all_empty && counting) {
        if ((ends ? range : t_leave) <= count_end) {
          unknown += cells;
        } else {  // counting ends inside the block: the cells entered before count_end
          unknown += static_cast<std::uint32_t>(
              1 + crossings_before(next_x, inv_delta_x, count_end, true, kx) +
              crossings_before(next_y, inv_delta_y, count_end, true, ky));
        }
      }
      ix += static_cast<std::int32_t>(kx) * step_x;
      iy += static_cast<std::int32_t>(ky) * step_y;
      if (ends) break;
      if (t_leave >= box_exit) {
        if (t_leave < count_end)
          unknown += static_cast<std::uint32_t>(std::abs(ex - ix) + std::abs(ey - iy));
        break;
      }
      if (t_leave >= count_end) {  // past counting: nothing to find above or below every patch
        const double z1 = origin.z() + d.z() * t_leave;
        if ((d.z() >= 0 && z1 > top_bound) || (d.z() <= 0 && z1 < bottom_bound)) break;
      }
      // (k > 0 only: an axis the ray does not step along has delta = inf, and 0 * inf is NaN.)
      if (via_x) {
        ix += step_x;
        next_x += static_cast<double>(nx) * delta_x;
        if (ky > 0) next_y += static_cast<double>(ky) * delta_y;
      } else {
        iy += step_y;
        next_y += static_cast<double>(ny) * delta_y;
        if (kx > 0) next_x += static_cast<double>(kx) * delta_x;
      }
      t0 = t_leave;
      continue;
    }

    // Cell by cell through the block, as raycast() walks, with the crossing times in fixed
    // point; the doubles are written back when the walk leaves the block.
    const std::uint64_t* empty = tile ? tile->empty.data() : nullptr;
    std::int64_t rx = nx, ry = ny;  // steps left before the block is left
    const std::int64_t fdx = to_fixed(delta_x), fdy = to_fixed(delta_y);
    const std::int64_t fx0 = to_fixed(next_x), fy0 = to_fixed(next_y);
    std::int64_t fx = fx0, fy = fy0;
    const auto write_back = [&] {
      if (fx != fx0) next_x = from_fixed(fx);
      if (fy != fy0) next_y = from_fixed(fy);
    };
    // One step along x (`along_x`) or y, with masks instead of a branch on the axis (which
    // alternates unpredictably); returns the mask, all ones along x.
    const auto step = [&](bool along_x) {
      const std::int64_t mx = -static_cast<std::int64_t>(along_x), my = ~mx;
      const auto m32 = static_cast<std::int32_t>(mx);
      ix += step_x & m32;
      iy += step_y & ~m32;
      fx += fdx & mx;
      fy += fdy & my;
      rx += mx;
      ry += my;
      return m32;
    };
    if (mode == Mode::empty_only && count_unknown) {
      // Nothing can be hit: count the empty cells for as long as no limit (range, map, counting)
      // is reached; the general walk below takes the cell where one is.
      // The cells are collected as bits of the block and counted against its empty cells.
      const std::int64_t limit = to_fixed(std::min(std::min(range, box_exit), count_end));
      std::uint64_t path = 0;
      int bit = ((iy & (kB - 1)) << kBlockLog2) | (ix & (kB - 1));
      const int bit_x = step_x, bit_y = step_y * kB;
      bool left = false;
      std::int64_t f0 = -1;
      for (;;) {
        const std::int64_t f1 = std::min(fx, fy);
        if (f1 >= limit) break;
        ++visited;
        path |= std::uint64_t{1} << bit;
        const std::int32_t m32 = step(fx < fy);
        bit += (bit_x & m32) | (bit_y & ~m32);
        f0 = f1;
        if (rx == 0 || ry == 0) {
          left = true;
          break;
        }
      }
      unknown += static_cast<std::uint32_t>(std::bitset<64>(path & block->empty_bits).count());
      if (f0 >= 0) t0 = from_fixed(f0);
      if (left) {
        write_back();
        continue;
      }
    }
    const CellSpan* spans = tile ? tile->spans.data() : nullptr;
    const std::int64_t frange = to_fixed(range);
    for (;;) {
      const std::int64_t f1 = std::min(fx, fy);
      const bool last = f1 >= frange;
      const double t1 = last ? range : from_fixed(f1);
      ++visited;
      const bool counting = !count_unknown || t0 < count_end;
      const int local = ((iy & mask) << log2) | (ix & mask);
      const std::uint32_t is_empty =
          empty ? static_cast<std::uint32_t>((empty[local >> 6] >> (local & 63)) & 1u) : 1u;
      if (mode == Mode::test) {
        const double z0 = origin.z() + d.z() * t0, z1 = origin.z() + d.z() * t1;
        const float lo = static_cast<float>(std::min(z0, z1));
        const float hi = static_cast<float>(std::max(z0, z1));
        const CellSpan span = spans[local];
        // Clear of the span, clear of every patch (and an empty cell's span is clear of all).
        if (!(hi < span.bottom || lo > span.top)) {
          const PatchRange patches = tile->tile->patches(local);
          double best = kInf;
          int best_i = -1;
          for (int i = 0; i < patches.size(); ++i) {
            const Patch& p = patches[i];
            const float top = p.mean;
            const float bottom = detail::solid_bottom(p, i == 0, thickness, foot);
            if (hi < bottom || lo > top) continue;
            double th;
            if (z0 >= bottom && z0 <= top) {
              th = t0;
            } else if (z0 > top) {
              th = (top - origin.z()) / d.z();
            } else {
              th = (bottom - origin.z()) / d.z();
            }
            if (th < best) {
              best = th;
              best_i = i;
            }
          }
          if (best_i >= 0) {
            result.hit = RayHit{{ix, iy}, best_i, std::clamp(best, t0, t1)};
            result.hit_patch = &patches[best_i];
            result.hit_patch_id = static_cast<std::int64_t>(tile->id_base) +
                                  tile->first[static_cast<std::size_t>(local)] + best_i;
            result.unknown_cells = unknown;
            result.cells_visited = visited;
            return result;
          }
        }
      }
      unknown += counting ? is_empty : 0u;
      if (last) goto done;
      const bool ax = fx < fy;  // the next step's axis
      if (leaves_box(ix, iy, ax, step_x, step_y, bx0, bx1, by0, by1, box_exit)) {
        if (count_unknown && t1 < count_end)
          unknown += static_cast<std::uint32_t>(std::abs(ex - ix) + std::abs(ey - iy));
        goto done;
      }
      if (!count_unknown || t1 >= count_end) {
        const double z1 = origin.z() + d.z() * t1;
        if ((d.z() >= 0 && z1 > top_bound) || (d.z() <= 0 && z1 < bottom_bound)) goto done;
      }
      step(ax);
      t0 = t1;
      if (rx == 0 || ry == 0) break;
    }
    write_back();
  }
done:
  result.unknown_cells = unknown;
  result.cells_visited = visited;
  return result;
}

}  // namespace strata::mapping
