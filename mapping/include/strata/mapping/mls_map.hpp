#pragma once
/// @file The multi-level surface map: an unbounded grid of cells holding patches (DESIGN.md 2).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <strata/mapping/cell_index.hpp>
#include <strata/mapping/mls_params.hpp>
#include <strata/mapping/tile.hpp>
#include <unordered_map>
#include <vector>

namespace strata::mapping {

struct MapDelta;
class MlsMap;
MapDelta replace_map(MlsMap& map, MlsMap rebuilt);

/// An MLS map. Cells live in tiles of tile_size x tile_size, allocated on demand and found by a
/// hash of the tile index, so the map grows without bound in x and y. A value type: copies are
/// deep. Not thread-safe for writes; concurrent reads are fine.
class MlsMap {
 public:
  /// @throws std::invalid_argument when validate(params) reports a problem.
  explicit MlsMap(const MlsParams& params = {});

  const MlsParams& params() const { return params_; }
  double resolution() const { return params_.resolution; }
  int tile_size() const { return 1 << tile_log2_; }
  int tile_log2() const { return tile_log2_; }

  /// The cell containing world point (x, y) [m].
  CellIndex cell_at(double x, double y) const {
    return {static_cast<std::int32_t>(std::floor(x * inv_resolution_)),
            static_cast<std::int32_t>(std::floor(y * inv_resolution_))};
  }
  /// Centre of a cell in world coordinates [m].
  Eigen::Vector2d cell_center(CellIndex c) const {
    return {(c.x + 0.5) * params_.resolution, (c.y + 0.5) * params_.resolution};
  }
  TileIndex tile_of(CellIndex c) const { return {c.x >> tile_log2_, c.y >> tile_log2_}; }
  int local_index(CellIndex c) const {
    const std::int32_t mask = (1 << tile_log2_) - 1;
    return ((c.y & mask) << tile_log2_) | (c.x & mask);
  }

  /// Patches of a cell, sorted by height; empty for unknown cells.
  PatchRange patches(CellIndex c) const;

  /// The tile, or nullptr when no patch was ever stored in it.
  const Tile* find_tile(TileIndex t) const;
  Tile* find_tile(TileIndex t);
  /// The tile, allocated when missing.
  Tile& tile(TileIndex t);

  /// Replaces the patches of a cell (sorted by height, disjoint, at most 255). Raises the
  /// revision but returns no delta: layers derived from the map recompute in full afterwards.
  /// Changes that layers follow incrementally go through insert_scan or apply_edits.
  void set_patches(CellIndex c, const Patch* patches, int n);

  /// Counts the changes of the patches (DESIGN.md 2, "Revisions and deltas"); copies keep it.
  /// A derived layer records the revision it reflects.
  std::uint64_t revision() const { return revision_; }
  /// Marks one change; for writers that fill tiles directly (insertion, edits, decoding).
  std::uint64_t raise_revision() { return ++revision_; }

  /// Calls fn(TileIndex, const Tile&) for every allocated tile, in unspecified order.
  void for_each_tile(const std::function<void(TileIndex, const Tile&)>& fn) const;
  /// Calls fn(CellIndex, PatchRange) for every cell with at least one patch.
  void for_each_cell(const std::function<void(CellIndex, PatchRange)>& fn) const;

  std::size_t tile_count() const { return tiles_.size(); }
  /// Total patches in the map.
  std::size_t patch_count() const;
  /// Heap bytes held by the map (tiles, pools, hash table), by capacity.
  std::size_t memory_bytes() const;

  /// Bounding box of the allocated tiles in tile coordinates, inclusive; nullopt when empty.
  struct TileBounds {
    TileIndex min, max;
  };
  std::optional<TileBounds> tile_bounds() const;
  /// Lowest patch bottom and highest patch top ever stored [m]; nullopt when empty.
  std::optional<std::pair<float, float>> height_bounds() const;

  /// Widens the recorded height bounds; for writers that fill tiles directly.
  void note_heights(float min_bottom, float max_top) {
    min_height_ = std::min(min_height_, min_bottom);
    max_height_ = std::max(max_height_, max_top);
  }

  /// Compacts every tile (drops relocation garbage and spare capacity).
  void shrink_to_fit();

  /// Same parameters and the same patches in every cell (storage layout and revision may differ).
  bool operator==(const MlsMap& other) const;
  bool operator!=(const MlsMap& other) const { return !(*this == other); }

 private:
  void note_tile(TileIndex t);
  friend MapDelta replace_map(MlsMap& map, MlsMap rebuilt);

  MlsParams params_;
  int tile_log2_;
  double inv_resolution_;
  std::unordered_map<std::uint64_t, Tile> tiles_;
  TileBounds bounds_{};
  float min_height_ = INFINITY;
  float max_height_ = -INFINITY;
  std::uint64_t revision_ = 0;
};

}  // namespace strata::mapping
