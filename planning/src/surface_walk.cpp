#include <algorithm>
#include <cmath>
#include <strata/mapping/map_range.hpp>
#include <strata/planning/surface_walk.hpp>

namespace strata::planning {

std::optional<mapping::PatchRef> patch_near(const Surface& s, double x, double y, double z) {
  if (!in_range(*s.map, x, y)) return std::nullopt;  // NaN or beyond the map: on no patch
  const mapping::CellIndex c = s.map->cell_at(x, y);
  const auto i = mapping::closest_level(s.map->patches(c), static_cast<float>(z),
                                        static_cast<float>(s.level_tolerance));
  if (!i) return std::nullopt;
  return mapping::PatchRef{c, *i};
}

float traversability(const Surface& s, const mapping::PatchRef& ref) {
  const auto t = s.traversability->value(ref);
  return t ? *t : 0.0f;
}

namespace {

// The per-cell test of the footprint: cell (cx, cy), at horizontal distance `d` from the centre,
// holds a patch on the centre's level that the robot can stand over.
bool cell_clear(const Surface& s, const mapping::Patch& base, mapping::CellIndex q, double d,
                double slope) {
  const mapping::PatchRange patches = s.map->patches(q);
  const auto level =
      mapping::closest_level(patches, base.mean, static_cast<float>(s.level_tolerance));
  if (!level) return false;  // unknown ground or a drop under the robot
  const int best = *level;
  const mapping::Patch& p = patches[best];
  if (p.is_vertical()) {
    // Judged by its top (DESIGN.md 3): only a top level with all its neighbours passes.
    const auto b = s.traversability->base({q, best});
    if (!b || *b <= 0.0f) return false;
  }
  if (best + 1 < patches.size() &&
      patches[best + 1].bottom() - p.mean < static_cast<float>(s.footprint.robot_height)) {
    return false;
  }
  return std::abs(p.mean - base.mean) <= s.cost.max_step + d * slope;
}

}  // namespace

bool footprint_clear(const Surface& s, const mapping::PatchRef& centre, double x, double y,
                     double yaw) {
  const mapping::MlsMap& map = *s.map;
  const mapping::Patch& base = map.patches(centre.cell)[centre.index];
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const double hl = 0.5 * s.footprint.length + s.footprint.clearance;
  const double hw = 0.5 * s.footprint.width + s.footprint.clearance;
  const double h = 0.5 * map.resolution();
  // Half extents of the rectangle along x and y, and of a cell along the rectangle's axes.
  const double ex = hl * std::abs(c) + hw * std::abs(sn), ey = hl * std::abs(sn) + hw * std::abs(c);
  const double ecell = h * (std::abs(c) + std::abs(sn));
  const double slope = std::tan(s.footprint.max_slope);
  const mapping::CellIndex lo = map.cell_at(x - ex, y - ey), hi = map.cell_at(x + ex, y + ey);
  for (int cy = lo.y; cy <= hi.y; ++cy) {
    for (int cx = lo.x; cx <= hi.x; ++cx) {
      const Eigen::Vector2d p = map.cell_center({cx, cy});
      const double dx = p.x() - x, dy = p.y() - y;
      // Every cell whose square the rectangle overlaps (separating axes: x, y and the
      // rectangle's own two), not only those whose centre it covers.
      const double along = c * dx + sn * dy, across = -sn * dx + c * dy;
      if (std::abs(dx) >= ex + h || std::abs(dy) >= ey + h || std::abs(along) >= hl + ecell ||
          std::abs(across) >= hw + ecell) {
        continue;
      }
      if (!cell_clear(s, base, {cx, cy}, std::hypot(dx, dy), slope)) return false;
    }
  }
  return true;
}

bool turning_room(const Surface& s, const mapping::PatchRef& centre, double x, double y) {
  const mapping::MlsMap& map = *s.map;
  const mapping::Patch& base = map.patches(centre.cell)[centre.index];
  const double reach = turning_radius(s.footprint);
  const double h = 0.5 * map.resolution();
  const double slope = std::tan(s.footprint.max_slope);
  const mapping::CellIndex lo = map.cell_at(x - reach, y - reach),
                           hi = map.cell_at(x + reach, y + reach);
  for (int cy = lo.y; cy <= hi.y; ++cy) {
    for (int cx = lo.x; cx <= hi.x; ++cx) {
      const Eigen::Vector2d p = map.cell_center({cx, cy});
      // Every cell whose square the disc overlaps: its nearest point lies within the reach.
      const double qx = std::max(0.0, std::abs(p.x() - x) - h),
                   qy = std::max(0.0, std::abs(p.y() - y) - h);
      if (qx * qx + qy * qy >= reach * reach) continue;
      if (!cell_clear(s, base, {cx, cy}, std::hypot(p.x() - x, p.y() - y), slope)) return false;
    }
  }
  return true;
}

bool turn_clear(const Surface& s, const mapping::PatchRef& centre, double x, double y,
                double yaw_from, double yaw_to) {
  const double turn = std::remainder(yaw_to - yaw_from, 2.0 * M_PI);
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / (5.0 * M_PI / 180.0))));
  for (int k = 0; k <= n; ++k) {
    if (!footprint_clear(s, centre, x, y, yaw_from + turn * k / n)) return false;
  }
  return true;
}

WalkResult walk_segment(const Surface& s, const mapping::PatchRef& start,
                        const Eigen::Vector2d& from, const Eigen::Vector2d& to, double yaw_from,
                        double yaw_to, bool check_footprint) {
  const mapping::MlsMap& map = *s.map;
  WalkResult w;
  w.end = start;
  const mapping::CellIndex a = map.cell_at(from.x(), from.y()), b = map.cell_at(to.x(), to.y());
  if (a != start.cell) {
    w.reason = "the start position is not on the start patch's cell";
    return w;
  }
  const int n = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
  const double dyaw = std::remainder(yaw_to - yaw_from, 2.0 * M_PI);
  mapping::PatchRef cur = start;
  float cur_top = map.patches(cur.cell)[cur.index].mean;
  Eigen::Vector2d prev = from;
  const float max_step = static_cast<float>(s.cost.max_step);
  for (int k = 1; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    const Eigen::Vector2d p = from + f * (to - from);
    const mapping::CellIndex c = k == n ? b : map.cell_at(p.x(), p.y());
    if (std::max(std::abs(c.x - cur.cell.x), std::abs(c.y - cur.cell.y)) > 1) {
      w.reason = "the walk skipped a cell";  // cannot happen in exact arithmetic
      return w;
    }
    float step_dz = 0.0f;
    if (c != cur.cell) {
      const mapping::PatchRange patches = map.patches(c);
      const auto level = mapping::closest_level(patches, cur_top, max_step);
      const int best = level ? *level : -1;
      if (best < 0) {
        w.reason = "no patch within the step limit at cell (" + std::to_string(c.x) + ", " +
                   std::to_string(c.y) + ")";
        return w;
      }
      const mapping::PatchRef next{c, best};
      const float t = traversability(s, next);
      if (t <= 0.0f) {
        w.reason = "non-traversable patch at cell (" + std::to_string(c.x) + ", " +
                   std::to_string(c.y) + ")";
        return w;
      }
      step_dz = patches[best].mean - cur_top;
      const double d = std::sqrt((p - prev).squaredNorm() + static_cast<double>(step_dz) * step_dz);
      w.length += d;
      w.cost += step_cost(d, t, s.cost.penalty_weight);
      cur = next;
      cur_top = patches[best].mean;
      ++w.steps;
    } else {
      const double d = (p - prev).norm();
      w.length += d;
      w.cost += d;
    }
    prev = p;
    if (check_footprint && !footprint_clear(s, cur, p.x(), p.y(), yaw_from + f * dyaw)) {
      w.reason = "the footprint does not fit at (" + std::to_string(p.x()) + ", " +
                 std::to_string(p.y()) + ")";
      return w;
    }
  }
  if (n == 0) {
    w.length = (to - from).norm();
    w.cost = w.length;
  }
  w.end = cur;
  w.valid = true;
  return w;
}

}  // namespace strata::planning
