#pragma once
// Internal: the per-cell and per-tile work shared by build_patch_graph and update_patch_graph.

#include <cstdint>
#include <strata/planning/patch_graph.hpp>
#include <vector>

namespace strata::planning::detail {

/// A tile's 3 x 3 neighbourhood, looked up once: map tiles, traversability tiles and graph
/// blocks ([dy + 1][dx + 1]; nullptr where absent).
struct TileContext {
  mapping::TileIndex tile;
  const mapping::Tile* map[3][3] = {};
  const mapping::TraversabilityMap::TileLayer* trav[3][3] = {};
  const PatchGraph::Block* block[3][3] = {};
  std::uint32_t block_index = 0;
};

/// The context of block `b` (whose tile must be in the map).
/// @throws std::invalid_argument when the layer does not cover the map's patches there.
TileContext tile_context(const PatchGraph& g, const mapping::MlsMap& map,
                         const mapping::TraversabilityMap& layer, std::uint32_t b);

/// Writes traversability, centre, block and the 8 edges of every patch of cell `local` of the
/// context's tile (ids from the blocks of the context, which must already number the map).
void compute_cell(PatchGraph& g, const mapping::MlsMap& map, const TileContext& ctx, int local);

/// Marks ids [begin, end) unused: no traversability, no edges, no component.
void clear_ids(PatchGraph& g, std::uint32_t begin, std::uint32_t end, std::uint32_t block);

/// Spare ids a block reserves beyond its patches, so that a few new patches need no move.
inline std::uint32_t block_capacity(std::uint32_t count) { return count + count / 8 + 16; }

/// Per-tile offsets of each cell's first patch, from the map tile (cells + 1 entries).
std::vector<std::uint32_t> cell_offsets(const mapping::Tile* tile, int cells);

/// Labels the components of block b's traversable nodes along edges inside the block.
void label_local_components(PatchGraph& g, std::uint32_t b);

/// Block b's links to other blocks (local components joined by an edge across its border), from
/// the current local labels of b and of its neighbours.
void collect_links(PatchGraph& g, std::uint32_t b);

/// Joins the local components along the blocks' links: fills component_root and
/// traversable_nodes.
void label_global_components(PatchGraph& g);

}  // namespace strata::planning::detail
