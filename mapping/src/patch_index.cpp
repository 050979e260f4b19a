#include <algorithm>
#include <cmath>
#include <optional>
#include <strata/mapping/parallel_for.hpp>
#include <strata/mapping/patch_index.hpp>

namespace strata::mapping {

std::int64_t PatchIndex::find(PatchRef ref, int tile_log2) const {
  const TileIndex t{ref.cell.x >> tile_log2, ref.cell.y >> tile_log2};
  const auto it = tile_slot.find(tile_key(t));
  if (it == tile_slot.end() || ref.index < 0) return -1;
  const std::int32_t mask = (1 << tile_log2) - 1;
  const int local = ((ref.cell.y & mask) << tile_log2) | (ref.cell.x & mask);
  const auto& first = cell_first[it->second];
  const std::uint32_t begin = first[static_cast<std::size_t>(local)];
  if (static_cast<std::uint32_t>(ref.index) >= first[static_cast<std::size_t>(local) + 1] - begin)
    return -1;
  return static_cast<std::int64_t>(tile_start[it->second]) + begin +
         static_cast<std::uint32_t>(ref.index);
}

PatchIndex build_patch_index(const MlsMap& map, std::vector<TileIndex> tiles) {
  PatchIndex index;
  if (tiles.empty()) {
    map.for_each_tile([&](TileIndex t, const Tile&) { tiles.push_back(t); });
  }
  // Key order: deterministic numbering whatever the hash map's order.
  std::sort(tiles.begin(), tiles.end(),
            [](TileIndex a, TileIndex b) { return tile_key(a) < tile_key(b); });
  tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
  index.tiles = tiles;
  const int log2 = map.tile_log2();
  const int size = 1 << log2;
  const int cells = size * size;

  // Pass 1: numbering.
  std::uint32_t total = 0;
  for (std::size_t s = 0; s < tiles.size(); ++s) {
    index.tile_slot.emplace(tile_key(tiles[s]), static_cast<std::uint32_t>(s));
    index.tile_start.push_back(total);
    std::vector<std::uint32_t> first(static_cast<std::size_t>(cells) + 1, 0);
    const Tile* tile = map.find_tile(tiles[s]);
    std::uint32_t n = 0;
    for (int c = 0; c < cells; ++c) {
      first[static_cast<std::size_t>(c)] = n;
      n += tile ? static_cast<std::uint32_t>(tile->patch_count(c)) : 0u;
    }
    first[static_cast<std::size_t>(cells)] = n;
    total += n;
    index.cell_first.push_back(std::move(first));
  }
  index.refs.resize(total);
  index.neighbours.assign(total, {-1, -1, -1, -1, -1, -1, -1, -1});

  // Pass 2: neighbours, with the 3 x 3 block of tiles around each tile looked up once. Tiles
  // write disjoint ranges of refs and neighbours, so they run in parallel.
  const float limit = static_cast<float>(map.params().max_neighbour_dz);
  parallel_for(
      tiles.size(),
      [&](std::size_t s) {
        const TileIndex ti = tiles[s];
        const Tile* tile = map.find_tile(ti);
        if (!tile) return;
        const Tile* around[3][3];
        std::int64_t around_slot[3][3];
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const TileIndex t{ti.x + dx, ti.y + dy};
            around[dy + 1][dx + 1] = map.find_tile(t);
            const auto it = index.tile_slot.find(tile_key(t));
            around_slot[dy + 1][dx + 1] = it == index.tile_slot.end()
                                              ? std::int64_t{-1}
                                              : static_cast<std::int64_t>(it->second);
          }
        }
        for (int ly = 0; ly < size; ++ly) {
          for (int lx = 0; lx < size; ++lx) {
            const int local = (ly << log2) | lx;
            const PatchRange own = tile->patches(local);
            if (own.empty()) continue;
            const std::uint32_t base =
                index.tile_start[s] + index.cell_first[s][static_cast<std::size_t>(local)];
            const CellIndex cell{ti.x * size + lx, ti.y * size + ly};
            for (int i = 0; i < own.size(); ++i)
              index.refs[base + static_cast<std::uint32_t>(i)] = {cell, i};
            for (std::size_t k = 0; k < kNeighbourOffsets.size(); ++k) {
              int nx = lx + kNeighbourOffsets[k][0], ny = ly + kNeighbourOffsets[k][1];
              const int tx = nx < 0 ? 0 : (nx >= size ? 2 : 1);
              const int ty = ny < 0 ? 0 : (ny >= size ? 2 : 1);
              const Tile* nt = around[ty][tx];
              if (!nt) continue;
              nx = (nx + size) & (size - 1);
              ny = (ny + size) & (size - 1);
              const int nlocal = (ny << log2) | nx;
              const PatchRange cand = nt->patches(nlocal);
              const std::int64_t slot = around_slot[ty][tx];
              for (int i = 0; i < own.size(); ++i) {
                // The rule of neighbour_in, on the tile looked up once above.
                const std::optional<int> level = closest_level(cand, own[i].mean, limit);
                if (!level) continue;
                const int best = *level;
                if (slot < 0) {
                  index.neighbours[base + static_cast<std::uint32_t>(i)][k] = kNeighbourNotIndexed;
                  continue;
                }
                const auto us = static_cast<std::size_t>(slot);
                index.neighbours[base + static_cast<std::uint32_t>(i)][k] =
                    static_cast<std::int32_t>(
                        index.tile_start[us] +
                        index.cell_first[us][static_cast<std::size_t>(nlocal)] +
                        static_cast<std::uint32_t>(best));
              }
            }
          }
        }
      },
      4);
  return index;
}

}  // namespace strata::mapping
