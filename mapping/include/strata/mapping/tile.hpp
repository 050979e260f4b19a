#pragma once
/// @file A square block of cells, allocated when the first patch lands in it.

#include <cstdint>
#include <strata/mapping/patch.hpp>
#include <vector>

namespace strata::mapping {

/// Read-only view of the patches of one cell, sorted by height (lowest first).
struct PatchRange {
  const Patch* first = nullptr;
  const Patch* last = nullptr;
  const Patch* begin() const { return first; }
  const Patch* end() const { return last; }
  int size() const { return static_cast<int>(last - first); }
  bool empty() const { return first == last; }
  const Patch& operator[](int i) const { return first[i]; }
};

/// Cells of one tile. Each cell's patches are a contiguous block of a shared pool; a block's
/// capacity is the next power of two of its size, so a cell that outgrows it moves to the pool's
/// end and its old block becomes garbage, reclaimed by compaction once it is half the pool. One
/// 4-byte slot per cell (offset << 8 | size) keeps the tile small and the ray caster's test for
/// an empty cell a single load.
class Tile {
 public:
  /// @param size_log2 log2 of the cells per side.
  explicit Tile(int size_log2);

  int size_log2() const { return size_log2_; }
  int cell_count() const { return 1 << (2 * size_log2_); }

  /// Patches of the cell with local index `local` (y * size + x).
  PatchRange patches(int local) const {
    const std::uint32_t s = slots_[static_cast<std::size_t>(local)];
    const Patch* p = pool_.data() + (s >> 8);
    return {p, p + (s & 0xff)};
  }
  int patch_count(int local) const {
    return static_cast<int>(slots_[static_cast<std::size_t>(local)] & 0xff);
  }

  /// Replaces the patches of cell `local` by `patches[0, n)`, n <= 255.
  void set_patches(int local, const Patch* patches, int n);

  /// Mutable access to an existing patch, for in-place bookkeeping (exploration, traversability).
  Patch& patch(int local, int i) {
    return pool_[(slots_[static_cast<std::size_t>(local)] >> 8) + static_cast<std::uint32_t>(i)];
  }

  /// Drops garbage and spare capacity (after a batch of inserts, before measuring or saving).
  void shrink_to_fit();

  /// Patches in the tile.
  std::size_t total_patches() const { return live_; }
  /// Heap bytes held (slots and pool, by capacity) plus the object itself.
  std::size_t memory_bytes() const;

 private:
  void compact();

  int size_log2_;
  std::vector<std::uint32_t> slots_;
  std::vector<Patch> pool_;
  std::size_t live_ = 0;     // patches in use
  std::size_t garbage_ = 0;  // pool entries no cell refers to
};

}  // namespace strata::mapping
