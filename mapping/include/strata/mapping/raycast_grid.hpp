#pragma once
/// @file Many ray casts through one revision of a map (information gain, candidate checks): the
/// answers of raycast() at a fraction of the cost, and a dense numbering of the patches.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/raycast.hpp>
#include <utility>
#include <vector>

namespace strata::mapping {

/// A read-only view of a map for repeated ray casting. It keeps the map's tiles in a dense table
/// over their bounding box (no hash lookup per cell) and summarises blocks of 8 x 8 cells by
/// their highest top, lowest bottom and number of empty cells. Where a ray crosses a block above
/// or below all its patches, and the block is wholly known or wholly unknown, the walk jumps to
/// the block's exit and counts its unknown cells in closed form; elsewhere it steps cell by cell
/// exactly as raycast() does. The answers are raycast()'s: the same hit (cell, patch, distance)
/// and unknown count, up to the corner crossings raycast() leaves open (a jump computes the
/// crossing times by multiplication where the step-by-step walk accumulates them, so a ray
/// through a cell corner to within rounding may be counted on the other side of it).
/// cells_visited counts the cells stepped through or jumped over.
///
/// It refers to the map: the map must outlive the grid and stay unchanged while it is used
/// (revision() is the map's revision it was built at). cast() is thread-safe.
class RaycastGrid {
 public:
  /// @throws std::invalid_argument when validate(params) reports a problem.
  explicit RaycastGrid(const MlsMap& map, const RaycastParams& params = {});

  /// raycast(map, origin, direction, params) (without the list of unknown cells).
  /// @throws std::invalid_argument on a non-finite origin, a zero direction, or an origin or ray
  /// end beyond the map's range (mapping/map_range.hpp).
  RaycastResult cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  /// The same with another max range [m] (> 0, finite; not checked).
  RaycastResult cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     double max_range) const;
  /// The same, counting unknown cells only in the cells the ray enters before `unknown_range`
  /// [m] (when the grid counts them at all); beyond it the walk only looks for the first hit and
  /// ends where none is possible any more (above the highest top going up, below the lowest
  /// bottom going down, past the map). unknown_range >= max_range: as above.
  RaycastResult cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     double max_range, double unknown_range) const;
  /// The same for a direction of unit length (within 1e-6), taken as it is: for callers that
  /// hold unit directions already (a scan pattern's rays, rotated). Normalising puts a square
  /// root and a division before anything else the walk can do: 3-4 % of a viewpoint's gain.
  /// @throws std::invalid_argument as cast() does, and on a direction not of unit length.
  RaycastResult cast_unit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                          double max_range, double unknown_range) const;

  /// Dense number in [0, patch_count()) of patch `index` of `cell`; -1 when there is no such patch.
  std::int64_t patch_id(CellIndex cell, int index) const;
  /// Patches of the map.
  std::size_t patch_count() const { return patch_count_; }
  /// Patches of a cell, as map().patches(cell).
  PatchRange patches(CellIndex cell) const;

  const MlsMap& map() const { return *map_; }
  const RaycastParams& params() const { return params_; }
  /// Revision of the map the grid was built at.
  std::uint64_t revision() const { return revision_; }

 private:
  static constexpr int kBlockLog2 = 3;  // blocks of 8 x 8 cells
  struct Block {
    float max_top = -INFINITY;     // highest patch top [m]
    float min_bottom = INFINITY;   // lowest solid bottom of its patches (ray_walk.hpp) [m]
    std::uint16_t empty = 0;       // cells holding no patch
    std::uint64_t empty_bits = 0;  // bit (y % 8) * 8 + (x % 8): cell (x, y) holds no patch
  };
  // The height span of a cell's patches as the ray test sees them: a ray through the cell
  // entirely above `top` or below `bottom` hits none of them. An empty cell has top = -inf and
  // bottom = +inf, so every ray passes it.
  struct CellSpan {
    float top = -INFINITY;    // highest patch top [m]
    float bottom = INFINITY;  // lowest solid bottom of its patches (ray_walk.hpp) [m]
  };
  struct TileInfo {
    const Tile* tile = nullptr;
    std::uint32_t id_base = 0;         // dense number of the tile's first patch
    std::vector<std::uint32_t> first;  // per cell: offset of its first patch (cells + 1)
    std::vector<Block> blocks;         // row-major, (size / 8)^2
    std::vector<std::uint64_t> empty;  // bit per cell: holds no patch
    std::vector<CellSpan> spans;       // per cell
  };
  RaycastResult walk(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, double range,
                     double unknown_range) const;
  const TileInfo* info(std::int32_t tx, std::int32_t ty) const {
    if (tx < tile_x0_ || ty < tile_y0_ || tx >= tile_x0_ + tiles_x_ || ty >= tile_y0_ + tiles_y_) {
      return nullptr;
    }
    return table_[static_cast<std::size_t>(ty - tile_y0_) * static_cast<std::size_t>(tiles_x_) +
                  static_cast<std::size_t>(tx - tile_x0_)];
  }

  const MlsMap* map_;
  RaycastParams params_;
  std::uint64_t revision_ = 0;
  std::size_t patch_count_ = 0;
  // The map's height bounds, read once: every cast needs them, and the grid follows one
  // revision of the map.
  std::optional<std::pair<float, float>> height_bounds_;
  std::int32_t tile_x0_ = 0, tile_y0_ = 0, tiles_x_ = 0, tiles_y_ = 0;
  std::vector<TileInfo> infos_;
  std::vector<const TileInfo*> table_;  // row-major over the tile bounds; nullptr: no tile
};

}  // namespace strata::mapping
