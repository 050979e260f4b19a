#pragma once
// Internal: a set of cells kept as one byte per cell of each tile it reaches.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <strata/mapping/cell_index.hpp>
#include <unordered_map>
#include <vector>

namespace strata::planning::detail {

// One byte per cell of each tile it reaches (1: in the set), for sets spread over a few tiles.
class CellMask {
 public:
  explicit CellMask(int tile_log2) : log2_(tile_log2), size_(1 << tile_log2) {}

  // Marks the square of cells within `r` (Chebyshev) of c.
  void mark_square(mapping::CellIndex c, int r) {
    const int x0 = c.x - r, x1 = c.x + r, y0 = c.y - r, y1 = c.y + r;
    const mapping::TileIndex t{c.x >> log2_, c.y >> log2_};
    if ((x0 >> log2_) == t.x && (x1 >> log2_) == t.x && (y0 >> log2_) == t.y &&
        (y1 >> log2_) == t.y) {
      std::uint8_t* m = tile(t);  // fast path: the square lies in one tile
      const int mask = size_ - 1;
      for (int y = y0; y <= y1; ++y)
        std::memset(m + (((y & mask) << log2_) | (x0 & mask)), 1,
                    static_cast<std::size_t>(2 * r + 1));
      return;
    }
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const mapping::CellIndex q{x, y};
        tile({x >> log2_, y >> log2_})[local(q)] = 1;
      }
    }
  }

  const std::unordered_map<std::uint64_t, std::vector<std::uint8_t>>& tiles() const {
    return tiles_;
  }

  /// Whether cell c is in the set.
  bool contains(mapping::CellIndex c) const {
    const auto it = tiles_.find(mapping::tile_key({c.x >> log2_, c.y >> log2_}));
    return it != tiles_.end() && it->second[static_cast<std::size_t>(local(c))] != 0;
  }
  /// Whether any cell of tile t is in the set.
  bool touches_tile(mapping::TileIndex t) const { return tiles_.count(mapping::tile_key(t)) > 0; }

 private:
  int local(mapping::CellIndex c) const {
    return ((c.y & (size_ - 1)) << log2_) | (c.x & (size_ - 1));
  }
  std::uint8_t* tile(mapping::TileIndex t) {
    const std::uint64_t key = mapping::tile_key(t);
    if (key != last_key_ || !last_) {
      auto& v = tiles_[key];
      if (v.empty()) v.assign(static_cast<std::size_t>(size_) * static_cast<std::size_t>(size_), 0);
      last_ = v.data();
      last_key_ = key;
    }
    return last_;
  }

  int log2_, size_;
  std::unordered_map<std::uint64_t, std::vector<std::uint8_t>> tiles_;
  std::uint64_t last_key_ = 0;
  std::uint8_t* last_ = nullptr;
};

/// The same as one dense byte grid over the bounding box of the set: constant-time lookups for
/// the many tests of a roadmap's vertices and edges.
class DenseCellMask {
 public:
  /// The cells within `r` (Chebyshev) of each of `cells`.
  DenseCellMask(const std::vector<mapping::CellIndex>& cells, int r) {
    if (cells.empty()) return;
    lo_ = hi_ = cells.front();
    for (const mapping::CellIndex c : cells) {
      lo_ = {std::min(lo_.x, c.x), std::min(lo_.y, c.y)};
      hi_ = {std::max(hi_.x, c.x), std::max(hi_.y, c.y)};
    }
    lo_ = {lo_.x - r, lo_.y - r};
    hi_ = {hi_.x + r, hi_.y + r};
    width_ = static_cast<std::size_t>(hi_.x - lo_.x + 1);
    cells_.assign(width_ * static_cast<std::size_t>(hi_.y - lo_.y + 1), 0);
    for (const mapping::CellIndex c : cells) {
      for (int y = c.y - r; y <= c.y + r; ++y) {
        std::memset(&cells_[static_cast<std::size_t>(y - lo_.y) * width_ +
                            static_cast<std::size_t>(c.x - r - lo_.x)],
                    1, static_cast<std::size_t>(2 * r + 1));
      }
    }
  }
  bool empty() const { return cells_.empty(); }
  bool contains(mapping::CellIndex c) const {
    if (cells_.empty() || c.x < lo_.x || c.y < lo_.y || c.x > hi_.x || c.y > hi_.y) return false;
    return cells_[static_cast<std::size_t>(c.y - lo_.y) * width_ +
                  static_cast<std::size_t>(c.x - lo_.x)] != 0;
  }
  /// Whether the box [a, b] (any corner order) misses the set's bounding box.
  bool box_outside(mapping::CellIndex a, mapping::CellIndex b) const {
    return cells_.empty() || std::max(a.x, b.x) < lo_.x || std::min(a.x, b.x) > hi_.x ||
           std::max(a.y, b.y) < lo_.y || std::min(a.y, b.y) > hi_.y;
  }

 private:
  mapping::CellIndex lo_, hi_;
  std::size_t width_ = 0;
  std::vector<std::uint8_t> cells_;
};

}  // namespace strata::planning::detail
