#pragma once
// Internal: how far a beam endpoint lies from the MLS surface, the measure of MCL's likelihood.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <strata/mapping/mls_map.hpp>

namespace strata::estimation::detail {

/// Patches of a cell through a one-tile cache: consecutive endpoints of a scan mostly share a tile.
class TileCursor {
 public:
  explicit TileCursor(const mapping::MlsMap& map) : map_(map) {}
  mapping::PatchRange patches(mapping::CellIndex c) {
    const mapping::TileIndex t = map_.tile_of(c);
    if (!valid_ || !(t == tile_index_)) {
      tile_ = map_.find_tile(t);
      tile_index_ = t;
      valid_ = true;
    }
    return tile_ ? tile_->patches(map_.local_index(c)) : mapping::PatchRange{};
  }

 private:
  const mapping::MlsMap& map_;
  const mapping::Tile* tile_ = nullptr;
  mapping::TileIndex tile_index_{};
  bool valid_ = false;
};

/// Vertical distance from z to the nearest patch span of a cell; infinity for an unknown cell.
inline float distance_in_cell(mapping::PatchRange patches, float z, float thickness) {
  float best = std::numeric_limits<float>::infinity();
  for (const mapping::Patch& p : patches) {
    const float bottom = p.mean - std::max(p.depth, thickness);
    const float d = z > p.mean ? z - p.mean : (z < bottom ? bottom - z : 0.0f);
    best = std::min(best, d);
  }
  return best;
}

/// Distance of endpoint q to the surface: in its own cell vertically, and through the cell
/// boundary nearest in x and in y, so that a wall hit a little in front of the wall's cell still
/// counts as near it. Capped at `cap`.
inline float endpoint_distance(const mapping::MlsMap& map, TileCursor& cursor,
                               const Eigen::Vector3f& q, float thickness, float cap) {
  const float inv = static_cast<float>(1.0 / map.resolution());
  const float gx = q.x() * inv, gy = q.y() * inv;
  const mapping::CellIndex c{static_cast<std::int32_t>(std::floor(gx)),
                             static_cast<std::int32_t>(std::floor(gy))};
  float d = distance_in_cell(cursor.patches(c), q.z(), thickness);
  const float res = static_cast<float>(map.resolution());
  const float fx = gx - static_cast<float>(c.x), fy = gy - static_cast<float>(c.y);
  const float bx = (fx < 0.5f ? fx : 1.0f - fx) * res;  // to the nearer x boundary
  const float by = (fy < 0.5f ? fy : 1.0f - fy) * res;
  if (bx < d) {
    const float dz =
        distance_in_cell(cursor.patches({fx < 0.5f ? c.x - 1 : c.x + 1, c.y}), q.z(), thickness);
    d = std::min(d, std::sqrt(bx * bx + dz * dz));
  }
  if (by < d) {
    const float dz =
        distance_in_cell(cursor.patches({c.x, fy < 0.5f ? c.y - 1 : c.y + 1}), q.z(), thickness);
    d = std::min(d, std::sqrt(by * by + dz * dz));
  }
  return std::min(d, cap);
}

}  // namespace strata::estimation::detail
