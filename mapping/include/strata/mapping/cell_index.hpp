#pragma once
/// @file Integer cell coordinates of the unbounded grid and their split into tiles.

#include <cstdint>
#include <functional>

namespace strata::mapping {

/// Global cell coordinates: cell (x, y) covers [x r, (x + 1) r) x [y r, (y + 1) r), r = resolution.
struct CellIndex {
  std::int32_t x = 0;
  std::int32_t y = 0;
  bool operator==(const CellIndex& o) const { return x == o.x && y == o.y; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

/// Tile coordinates: tile (x, y) holds cells [x s, (x + 1) s) x [y s, (y + 1) s), s = tile size.
struct TileIndex {
  std::int32_t x = 0;
  std::int32_t y = 0;
  bool operator==(const TileIndex& o) const { return x == o.x && y == o.y; }
};

/// One 64-bit key per tile for the hash map.
inline std::uint64_t tile_key(TileIndex t) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t.x)) << 32) |
         static_cast<std::uint32_t>(t.y);
}

inline TileIndex tile_from_key(std::uint64_t key) {
  return {static_cast<std::int32_t>(static_cast<std::uint32_t>(key >> 32)),
          static_cast<std::int32_t>(static_cast<std::uint32_t>(key & 0xffffffffu))};
}

}  // namespace strata::mapping
