// update_patch_graph: the patch graph as a layer that follows map deltas (DESIGN.md 2).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/mapping/parallel_for.hpp>
#include <strata/planning/patch_graph.hpp>
#include <unordered_map>
#include <unordered_set>

#include "cell_mask.hpp"
#include "patch_graph_build.hpp"

namespace strata::planning {
namespace {

std::uint64_t cell_key(mapping::CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

// A tile whose numbering changes: its old ids and, per old offset, the new offset (or none).
struct Renumbering {
  std::uint32_t block = 0;
  std::uint32_t old_first = 0, old_count = 0;
  std::uint32_t new_first = 0, new_capacity = 0;
  std::vector<std::uint32_t> new_offset;
  std::shared_ptr<const std::vector<std::uint32_t>> cell_first;  // new
};

// The new offsets of a renumbered tile's old patches: unchanged cells keep their order; a
// touched cell maps its old patches through the delta (merged patches share a new index).
Renumbering renumber(const PatchGraph& g, const mapping::MlsMap& map, std::uint32_t b,
                     const std::unordered_map<std::uint64_t, std::size_t>& touched,
                     const mapping::MapDelta& delta) {
  const PatchGraph::Block& block = g.blocks[b];
  const int log2 = g.tile_log2, size = 1 << log2, cells = size * size;
  Renumbering r;
  r.block = b;
  r.old_first = block.first;
  r.old_count = block.count();
  r.cell_first = std::make_shared<const std::vector<std::uint32_t>>(
      detail::cell_offsets(map.find_tile(block.tile), cells));
  const std::vector<std::uint32_t>& oc = *block.cell_first;
  const std::vector<std::uint32_t>& nc = *r.cell_first;
  r.new_offset.assign(r.old_count, PatchGraph::kNoEdge);
  for (int local = 0; local < cells; ++local) {
    const auto l = static_cast<std::size_t>(local);
    const std::uint32_t n_old = oc[l + 1] - oc[l];
    if (n_old == 0) continue;
    const mapping::CellIndex cell{block.tile.x * size + (local & (size - 1)),
                                  block.tile.y * size + (local >> log2)};
    const auto it = touched.find(cell_key(cell));
    for (std::uint32_t k = 0; k < n_old; ++k) {
      std::int64_t to = k;
      if (it != touched.end()) {
        to = k < static_cast<std::uint32_t>(delta.old_count(it->second))
                 ? delta.new_index(it->second, static_cast<int>(k))
                 : mapping::MapDelta::kVanished;
      }
      if (to >= 0 && static_cast<std::uint32_t>(to) < nc[l + 1] - nc[l]) {
        r.new_offset[oc[l] + k] = nc[l] + static_cast<std::uint32_t>(to);
      }
    }
  }
  return r;
}

void grow_arrays(PatchGraph& g, std::size_t n) {
  g.traversability.resize(n, 0.0f);
  g.centre.resize(n, Eigen::Vector3f::Zero());
  g.edge_target.resize(8 * n, PatchGraph::kNoEdge);
  g.edge_cost.resize(8 * n, 0.0f);
  g.node_block.resize(n, 0);
  g.local_component.resize(n, PatchGraph::kNoComponent);
}

using Touched = std::unordered_map<std::uint64_t, std::size_t>;  // cell key -> index in the delta

// The renumberings of the recounted tiles (new tiles get an empty block first) and their new
// ranges: in place when the tile still fits its block, else past the end of the ids, which then
// end at `next_free`.
std::vector<Renumbering> plan_moves(PatchGraph& g, const mapping::MlsMap& map,
                                    const std::unordered_set<std::uint64_t>& recount,
                                    const Touched& touched, const mapping::MapDelta& delta,
                                    std::size_t& next_free) {
  const int cells = 1 << (2 * g.tile_log2);
  std::vector<Renumbering> moves;
  for (const std::uint64_t key : recount) {
    if (!g.block_of.count(key)) {
      PatchGraph::Block b;
      b.tile = mapping::tile_from_key(key);
      b.first = static_cast<std::uint32_t>(g.nodes());
      b.cell_first = std::make_shared<const std::vector<std::uint32_t>>(
          static_cast<std::size_t>(cells) + 1, 0u);
      g.block_of.emplace(key, static_cast<std::uint32_t>(g.blocks.size()));
      g.blocks.push_back(std::move(b));
    }
    moves.push_back(renumber(g, map, g.block_of.at(key), touched, delta));
  }
  next_free = g.nodes();
  for (Renumbering& r : moves) {
    const PatchGraph::Block& block = g.blocks[r.block];
    const std::uint32_t count = r.cell_first->back();
    r.new_first = block.first;
    r.new_capacity = block.capacity;
    if (count > block.capacity) {
      r.new_first = static_cast<std::uint32_t>(next_free);
      r.new_capacity = detail::block_capacity(count);
      next_free += r.new_capacity;
    }
  }
  return moves;
}

// Edges into renumbered tiles come from the tiles themselves and from the ring of cells around
// them: point them at the new ids (edges into vanished patches start next to a touched cell, in
// a dirty cell, and are recomputed afterwards).
void remap_edges(PatchGraph& g, const mapping::MlsMap& map, const std::vector<Renumbering>& moves) {
  const int size = 1 << g.tile_log2;
  std::unordered_map<std::uint32_t, const Renumbering*> moved;  // block -> its renumbering
  for (const Renumbering& r : moves) moved.emplace(r.block, &r);
  // Each source once: a ring cell may border two renumbered tiles.
  std::vector<std::uint32_t> sources;
  for (const Renumbering& r : moves) {
    for (std::uint32_t id = r.old_first; id < r.old_first + r.old_count; ++id)
      sources.push_back(id);
    const mapping::TileIndex t = g.blocks[r.block].tile;
    for (int y = -1; y <= size; ++y) {
      const bool full_row = y == -1 || y == size;
      for (int x = -1; x <= size; x += (full_row || x == size) ? 1 : size + 1) {
        const mapping::CellIndex c{t.x * size + x, t.y * size + y};
        const auto bt = g.block_of.find(mapping::tile_key(map.tile_of(c)));
        if (bt == g.block_of.end() || moved.count(bt->second)) continue;
        const PatchGraph::Block& nb = g.blocks[bt->second];
        const auto l = static_cast<std::size_t>(map.local_index(c));
        for (std::uint32_t id = nb.first + (*nb.cell_first)[l];
             id < nb.first + (*nb.cell_first)[l + 1]; ++id) {
          sources.push_back(id);
        }
      }
    }
  }
  std::sort(sources.begin(), sources.end());
  sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
  for (const std::uint32_t id : sources) {
    for (std::size_t k = 0; k < 8; ++k) {
      std::uint32_t& v = g.edge_target[8 * std::size_t{id} + k];
      if (v == PatchGraph::kNoEdge) continue;
      const auto it = moved.find(g.node_block[v]);
      if (it == moved.end()) continue;
      const std::uint32_t off = it->second->new_offset[v - it->second->old_first];
      v = off == PatchGraph::kNoEdge ? PatchGraph::kNoEdge : it->second->new_first + off;
    }
  }
}

// Moves each renumbered tile's node data to its new ids.
void move_blocks(PatchGraph& g, const std::vector<Renumbering>& moves, std::size_t next_free) {
  if (next_free > g.nodes()) grow_arrays(g, next_free);
  for (const Renumbering& r : moves) {
    PatchGraph::Block& block = g.blocks[r.block];
    const std::uint32_t count = r.cell_first->back();
    std::vector<float> t(count, 0.0f);
    std::vector<Eigen::Vector3f> c(count, Eigen::Vector3f::Zero());
    std::vector<std::uint32_t> et(8 * std::size_t{count}, PatchGraph::kNoEdge);
    std::vector<float> ec(8 * std::size_t{count}, 0.0f);
    for (std::uint32_t k = 0; k < r.old_count; ++k) {
      const std::uint32_t to = r.new_offset[k];
      if (to == PatchGraph::kNoEdge) continue;
      const std::uint32_t from = r.old_first + k;
      t[to] = g.traversability[from];
      c[to] = g.centre[from];
      std::copy_n(g.edge_target.begin() + 8 * std::size_t{from}, 8,
                  et.begin() + 8 * std::size_t{to});
      std::copy_n(g.edge_cost.begin() + 8 * std::size_t{from}, 8, ec.begin() + 8 * std::size_t{to});
    }
    detail::clear_ids(g, block.first, block.first + block.capacity, r.block);
    block.first = r.new_first;
    block.capacity = r.new_capacity;
    block.cell_first = r.cell_first;
    detail::clear_ids(g, block.first, block.first + block.capacity, r.block);
    std::copy(t.begin(), t.end(), g.traversability.begin() + block.first);
    std::copy(c.begin(), c.end(), g.centre.begin() + block.first);
    std::copy(et.begin(), et.end(), g.edge_target.begin() + 8 * std::size_t{block.first});
    std::copy(ec.begin(), ec.end(), g.edge_cost.begin() + 8 * std::size_t{block.first});
  }
}

// How much the values of one recomputed cell moved (old values at the same ids).
CellChange cell_change(const PatchGraph& g, mapping::CellIndex cell, std::uint32_t base, int n,
                       const float* old_t, const float* old_z, bool recounted) {
  CellChange c{cell, 0.0f, 0.0f};
  if (recounted) {
    c.traversability = c.height = INFINITY;  // patches appeared, vanished or merged
    return c;
  }
  for (int i = 0; i < n; ++i) {
    const std::uint32_t id = base + static_cast<std::uint32_t>(i);
    c.traversability = std::max(c.traversability, std::abs(g.traversability[id] - old_t[i]));
    c.height = std::max(c.height, std::abs(g.centre[id].z() - old_z[i]));
  }
  return c;
}

// Recomputes the nodes of the dirty cells, tile by tile (tiles write disjoint id ranges: in
// parallel), noting in `u` how much each cell's values moved. Returns the blocks it touched.
std::vector<std::uint32_t> recompute_dirty(PatchGraph& g, const mapping::MlsMap& map,
                                           const mapping::TraversabilityMap& layer,
                                           const detail::CellMask& dirty, const Touched& touched,
                                           const mapping::MapDelta& delta, GraphUpdate& u) {
  const int log2 = g.tile_log2, size = 1 << log2, cells = size * size;
  std::vector<std::pair<std::uint64_t, const std::vector<std::uint8_t>*>> work;
  for (const auto& [key, mask] : dirty.tiles()) {
    if (g.block_of.count(key) && map.find_tile(mapping::tile_from_key(key)))
      work.emplace_back(key, &mask);
  }
  std::vector<std::vector<CellChange>> changes(work.size());
  std::vector<std::size_t> recomputed(work.size(), 0);
  mapping::parallel_for(
      work.size(),
      [&](std::size_t w) {
        const std::uint32_t b = g.block_of.at(work[w].first);
        const detail::TileContext ctx = detail::tile_context(g, map, layer, b);
        const PatchGraph::Block& block = g.blocks[b];
        float old_t[256], old_z[256];
        for (int local = 0; local < cells; ++local) {
          if (!(*work[w].second)[static_cast<std::size_t>(local)]) continue;
          const int n = ctx.map[1][1]->patch_count(local);
          const std::uint32_t base =
              block.first + (*block.cell_first)[static_cast<std::size_t>(local)];
          for (int i = 0; i < n; ++i) {
            old_t[i] = g.traversability[base + static_cast<std::uint32_t>(i)];
            old_z[i] = g.centre[base + static_cast<std::uint32_t>(i)].z();
          }
          detail::compute_cell(g, map, ctx, local);
          recomputed[w] += static_cast<std::size_t>(n);
          const mapping::CellIndex cell{block.tile.x * size + (local & (size - 1)),
                                        block.tile.y * size + (local >> log2)};
          const auto t = touched.find(cell_key(cell));
          const bool recounted =
              t != touched.end() && delta.old_count(t->second) != delta.new_count[t->second];
          const CellChange c = cell_change(g, cell, base, n, old_t, old_z, recounted);
          if (c.traversability > 0.0f || c.height > 0.0f) changes[w].push_back(c);
        }
      },
      1);
  std::vector<std::uint32_t> blocks;
  for (std::size_t w = 0; w < work.size(); ++w) {
    blocks.push_back(g.block_of.at(work[w].first));
    u.nodes_recomputed += recomputed[w];
    u.changes.insert(u.changes.end(), changes[w].begin(), changes[w].end());
  }
  return blocks;
}

}  // namespace

GraphUpdate update_patch_graph(PatchGraph& g, const mapping::MlsMap& map,
                               const mapping::TraversabilityMap& layer,
                               const mapping::MapDelta& delta,
                               const mapping::TraversabilityParams& trav) {
  if (layer.revision != map.revision()) {
    throw std::logic_error("update_patch_graph: the traversability layer reflects map revision " +
                           std::to_string(layer.revision) + ", the map is at " +
                           std::to_string(map.revision()) + "; update it first");
  }
  GraphUpdate u;
  if (!delta.follows(g.revision) || delta.revision != map.revision() ||
      g.tile_log2 != map.tile_log2() || g.resolution != map.resolution()) {
    g = build_patch_graph(map, layer, g.cost);
    u.full = true;
    u.nodes_recomputed = g.nodes();
    return u;
  }
  g.revision = map.revision();
  if (delta.cells.empty()) return u;
  // The cells whose nodes change: traversability moves within change_reach of the touched cells
  // and an edge reads the neighbour's value, one more.
  const int reach = mapping::change_reach(trav, map.resolution()) + 1;
  detail::CellMask dirty(g.tile_log2);
  Touched touched;
  touched.reserve(delta.size());
  std::unordered_set<std::uint64_t> recount;  // tiles whose patch counts changed, or new tiles
  for (std::size_t i = 0; i < delta.size(); ++i) {
    const mapping::CellIndex c = delta.cells[i];
    touched.emplace(cell_key(c), i);
    dirty.mark_square(c, reach);
    const mapping::TileIndex t = map.tile_of(c);
    if (!map.find_tile(t)) continue;
    if (delta.old_count(i) != delta.new_count[i] || !g.block_of.count(mapping::tile_key(t))) {
      recount.insert(mapping::tile_key(t));
    }
  }
  std::size_t next_free = 0;
  const std::vector<Renumbering> moves = plan_moves(g, map, recount, touched, delta, next_free);
  remap_edges(g, map, moves);
  move_blocks(g, moves, next_free);
  u.tiles_renumbered = moves.size();
  std::vector<std::uint32_t> relabel = recompute_dirty(g, map, layer, dirty, touched, delta, u);
  for (const Renumbering& r : moves) relabel.push_back(r.block);
  std::sort(relabel.begin(), relabel.end());
  relabel.erase(std::unique(relabel.begin(), relabel.end()), relabel.end());

  // Components: local ones of the changed tiles, their links and those of the tiles around them
  // (which name their local labels), then the join over all tiles' links.
  for (const std::uint32_t b : relabel) detail::label_local_components(g, b);
  std::vector<std::uint32_t> relink;
  for (const std::uint32_t b : relabel) {
    const mapping::TileIndex t = g.blocks[b].tile;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = g.block_of.find(mapping::tile_key({t.x + dx, t.y + dy}));
        if (it != g.block_of.end()) relink.push_back(it->second);
      }
    }
  }
  std::sort(relink.begin(), relink.end());
  relink.erase(std::unique(relink.begin(), relink.end()), relink.end());
  for (const std::uint32_t b : relink) detail::collect_links(g, b);
  detail::label_global_components(g);
  // Blocks that moved left their old ids unused: past half the id range, number afresh (the same
  // graph; ids are not kept across updates anyway).
  std::size_t used = 0;
  for (const PatchGraph::Block& b : g.blocks) used += b.capacity;
  if (g.nodes() > 2 * used + 4096) {
    const std::uint64_t revision = g.revision;
    g = build_patch_graph(map, layer, g.cost);
    g.revision = revision;
    u.compacted = true;
  }
  return u;
}

}  // namespace strata::planning
