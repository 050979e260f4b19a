#pragma once
/// @file A flat numbering of the patches of a set of tiles, with each patch's 8 neighbours:
/// the shared work of traversability, the planning graph and frontier search.

#include <array>
#include <cstdint>
#include <strata/mapping/cell_index.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <unordered_map>
#include <vector>

namespace strata::mapping {

/// Patches numbered tile by tile (in the order of `tiles`), cell by cell, lowest first.
/// neighbours[i][k] is the flat index of patch i's neighbour in direction kNeighbourOffsets[k]
/// (DESIGN.md section 2), kNoNeighbour when there is none, kNeighbourNotIndexed when it exists but
/// lies outside the indexed tiles.
inline constexpr std::int32_t kNoNeighbour = -1;
inline constexpr std::int32_t kNeighbourNotIndexed = -2;

struct PatchIndex {
  std::vector<TileIndex> tiles;
  /// Per tile: flat index of the tile's first patch; per cell: offset of the cell's first patch
  /// within the tile (cells + 1 entries, so cell c holds [first[c], first[c + 1])).
  std::vector<std::uint32_t> tile_start;
  std::vector<std::vector<std::uint32_t>> cell_first;
  std::vector<PatchRef> refs;  ///< Flat index -> (cell, index in cell).
  std::vector<std::array<std::int32_t, 8>> neighbours;
  std::unordered_map<std::uint64_t, std::uint32_t> tile_slot;  ///< tile_key -> position in tiles

  std::size_t size() const { return refs.size(); }

  /// Flat index of a patch, or -1 when its tile is not indexed or the index is out of range.
  std::int64_t find(PatchRef ref, int tile_log2) const;
};

/// Indexes the given tiles of `map` (all tiles when `tiles` is empty). Neighbours are searched in
/// the whole map, but only those inside the indexed tiles get an index.
PatchIndex build_patch_index(const MlsMap& map, std::vector<TileIndex> tiles = {});

}  // namespace strata::mapping
