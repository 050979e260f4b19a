#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <strata/mapping/parallel_for.hpp>
#include <strata/planning/patch_graph.hpp>

#include "patch_graph_build.hpp"

namespace strata::planning {

namespace detail {

TileContext tile_context(const PatchGraph& g, const mapping::MlsMap& map,
                         const mapping::TraversabilityMap& layer, std::uint32_t b) {
  TileContext ctx;
  ctx.block_index = b;
  ctx.tile = g.blocks[b].tile;
  const int cells = 1 << (2 * map.tile_log2());
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const mapping::TileIndex t{ctx.tile.x + dx, ctx.tile.y + dy};
      const mapping::Tile* tile = map.find_tile(t);
      ctx.map[dy + 1][dx + 1] = tile;
      const auto bt = g.block_of.find(mapping::tile_key(t));
      ctx.block[dy + 1][dx + 1] = bt == g.block_of.end() ? nullptr : &g.blocks[bt->second];
      if (!tile || tile->total_patches() == 0) continue;
      const auto lt = layer.tiles.find(mapping::tile_key(t));
      if (lt == layer.tiles.end() ||
          lt->second.first.size() != static_cast<std::size_t>(cells) + 1 ||
          lt->second.first.back() != tile->total_patches()) {
        throw std::invalid_argument(
            "build_patch_graph: the traversability layer does not cover the map at tile (" +
            std::to_string(t.x) + ", " + std::to_string(t.y) + "); compute it for this map");
      }
      ctx.trav[dy + 1][dx + 1] = &lt->second;
    }
  }
  return ctx;
}

void compute_cell(PatchGraph& g, const mapping::MlsMap& map, const TileContext& ctx, int local) {
  const int log2 = map.tile_log2();
  const int size = 1 << log2;
  const mapping::Tile* tile = ctx.map[1][1];
  const mapping::PatchRange own = tile->patches(local);
  if (own.empty()) return;
  const PatchGraph::Block& block = *ctx.block[1][1];
  const std::uint32_t base = block.first + (*block.cell_first)[static_cast<std::size_t>(local)];
  const mapping::TraversabilityMap::TileLayer& tl = *ctx.trav[1][1];
  const int lx = local & (size - 1), ly = local >> log2;
  const mapping::CellIndex cell{ctx.tile.x * size + lx, ctx.tile.y * size + ly};
  const Eigen::Vector2d c = map.cell_center(cell);
  const float limit = static_cast<float>(map.params().max_neighbour_dz);
  const float max_step = static_cast<float>(g.cost.max_step);
  if (tl.first[static_cast<std::size_t>(local) + 1] - tl.first[static_cast<std::size_t>(local)] !=
      static_cast<std::uint32_t>(own.size())) {
    throw std::invalid_argument(
        "build_patch_graph: the traversability layer does not match the map's patches");
  }
  for (int i = 0; i < own.size(); ++i) {
    const std::uint32_t id = base + static_cast<std::uint32_t>(i);
    const float t =
        tl.value[tl.first[static_cast<std::size_t>(local)] + static_cast<std::uint32_t>(i)];
    g.traversability[id] = t;
    g.centre[id] =
        Eigen::Vector3f(static_cast<float>(c.x()), static_cast<float>(c.y()), own[i].mean);
    g.node_block[id] = ctx.block_index;
    std::uint32_t* target = &g.edge_target[8 * static_cast<std::size_t>(id)];
    float* cost = &g.edge_cost[8 * static_cast<std::size_t>(id)];
    std::fill(target, target + 8, PatchGraph::kNoEdge);
    std::fill(cost, cost + 8, 0.0f);
    if (t <= 0.0f) continue;
    for (std::size_t k = 0; k < mapping::kNeighbourOffsets.size(); ++k) {
      int nx = lx + mapping::kNeighbourOffsets[k][0], ny = ly + mapping::kNeighbourOffsets[k][1];
      const int tx = nx < 0 ? 0 : (nx >= size ? 2 : 1);
      const int ty = ny < 0 ? 0 : (ny >= size ? 2 : 1);
      const mapping::Tile* nt = ctx.map[ty][tx];
      const PatchGraph::Block* nb = ctx.block[ty][tx];
      if (!nt || !nb || !ctx.trav[ty][tx]) continue;
      nx = (nx + size) & (size - 1);
      ny = (ny + size) & (size - 1);
      const int nlocal = (ny << log2) | nx;
      const auto level = mapping::closest_level(nt->patches(nlocal), own[i].mean, limit);
      if (!level) continue;
      const mapping::Patch& q = nt->patches(nlocal)[*level];
      if (std::abs(q.mean - own[i].mean) > max_step) continue;
      const auto& ntl = *ctx.trav[ty][tx];
      const float tv = ntl.value[ntl.first[static_cast<std::size_t>(nlocal)] +
                                 static_cast<std::uint32_t>(*level)];
      if (tv <= 0.0f) continue;
      const double hx = mapping::kNeighbourOffsets[k][0] * map.resolution();
      const double hy = mapping::kNeighbourOffsets[k][1] * map.resolution();
      const double dz = static_cast<double>(q.mean) - static_cast<double>(own[i].mean);
      target[k] = nb->first + (*nb->cell_first)[static_cast<std::size_t>(nlocal)] +
                  static_cast<std::uint32_t>(*level);
      cost[k] = static_cast<float>(
          step_cost(std::sqrt(hx * hx + hy * hy + dz * dz), tv, g.cost.penalty_weight));
    }
  }
}

void clear_ids(PatchGraph& g, std::uint32_t begin, std::uint32_t end, std::uint32_t block) {
  std::fill(g.traversability.begin() + begin, g.traversability.begin() + end, 0.0f);
  std::fill(g.edge_target.begin() + 8 * std::size_t{begin},
            g.edge_target.begin() + 8 * std::size_t{end}, PatchGraph::kNoEdge);
  std::fill(g.local_component.begin() + begin, g.local_component.begin() + end,
            PatchGraph::kNoComponent);
  std::fill(g.node_block.begin() + begin, g.node_block.begin() + end, block);
}

std::vector<std::uint32_t> cell_offsets(const mapping::Tile* tile, int cells) {
  std::vector<std::uint32_t> first(static_cast<std::size_t>(cells) + 1, 0);
  std::uint32_t n = 0;
  for (int c = 0; c < cells; ++c) {
    first[static_cast<std::size_t>(c)] = n;
    n += tile ? static_cast<std::uint32_t>(tile->patch_count(c)) : 0u;
  }
  first[static_cast<std::size_t>(cells)] = n;
  return first;
}

namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

}  // namespace

void label_local_components(PatchGraph& g, std::uint32_t b) {
  PatchGraph::Block& block = g.blocks[b];
  const std::uint32_t first = block.first, n = block.count();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::uint32_t u = 0; u < n; ++u) {
    if (!g.traversable(first + u)) continue;
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint32_t v = g.edge_target[8 * std::size_t{first + u} + k];
      if (v >= first && v < first + n) unite(parent, u, v - first);
    }
  }
  std::uint32_t labels = 0, traversable = 0;
  std::vector<std::uint32_t> label(n, PatchGraph::kNoComponent);
  for (std::uint32_t u = 0; u < n; ++u) {
    if (!g.traversable(first + u)) {
      g.local_component[first + u] = PatchGraph::kNoComponent;
      continue;
    }
    ++traversable;
    const std::uint32_t r = find_root(parent, u);
    if (label[r] == PatchGraph::kNoComponent) label[r] = labels++;
    g.local_component[first + u] = label[r];
  }
  block.components = labels;
  block.traversable = traversable;
}

void collect_links(PatchGraph& g, std::uint32_t bi) {
  PatchGraph::Block& b = g.blocks[bi];
  b.links.clear();
  const std::vector<std::uint32_t>& cf = *b.cell_first;
  const std::uint32_t first = b.first, n = b.count();
  const int size = 1 << g.tile_log2;
  // Only the border cells have edges that leave the tile.
  for (int ly = 0; ly < size; ++ly) {
    const bool edge_row = ly == 0 || ly == size - 1;
    for (int lx = 0; lx < size; lx += (edge_row || lx == size - 1) ? 1 : size - 1) {
      const auto local = static_cast<std::size_t>((ly << g.tile_log2) | lx);
      for (std::uint32_t u = first + cf[local]; u < first + cf[local + 1]; ++u) {
        const std::uint32_t lu = g.local_component[u];
        if (lu == PatchGraph::kNoComponent) continue;
        for (std::size_t k = 0; k < 8; ++k) {
          const std::uint32_t v = g.edge_target[8 * std::size_t{u} + k];
          if (v == PatchGraph::kNoEdge || (v >= first && v < first + n)) continue;
          const std::uint32_t lv = g.local_component[v];
          if (lv != PatchGraph::kNoComponent) b.links.push_back({lu, g.node_block[v], lv});
        }
      }
    }
  }
  std::sort(b.links.begin(), b.links.end());
  b.links.erase(std::unique(b.links.begin(), b.links.end()), b.links.end());
}

void label_global_components(PatchGraph& g) {
  std::uint32_t slots = 0;
  std::size_t traversable = 0;
  for (PatchGraph::Block& b : g.blocks) {
    b.component_base = slots;
    slots += b.components;
    traversable += b.traversable;
  }
  std::vector<std::uint32_t> parent(slots);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const PatchGraph::Block& b : g.blocks) {
    for (const auto& [lu, other, lv] : b.links)
      unite(parent, b.component_base + lu, g.blocks[other].component_base + lv);
  }
  g.component_root.resize(slots);
  for (std::uint32_t s = 0; s < slots; ++s) g.component_root[s] = find_root(parent, s);
  g.traversable_nodes = traversable;
}

}  // namespace detail

std::optional<std::uint32_t> PatchGraph::node(const mapping::PatchRef& ref) const {
  const mapping::TileIndex t{ref.cell.x >> tile_log2, ref.cell.y >> tile_log2};
  const auto it = block_of.find(mapping::tile_key(t));
  if (it == block_of.end() || ref.index < 0) return std::nullopt;
  const Block& b = blocks[it->second];
  const std::int32_t mask = (1 << tile_log2) - 1;
  const auto local =
      static_cast<std::size_t>(((ref.cell.y & mask) << tile_log2) | (ref.cell.x & mask));
  const std::vector<std::uint32_t>& cf = *b.cell_first;
  if (static_cast<std::uint32_t>(ref.index) >= cf[local + 1] - cf[local]) return std::nullopt;
  return b.first + cf[local] + static_cast<std::uint32_t>(ref.index);
}

mapping::PatchRef PatchGraph::ref(std::uint32_t id) const {
  const Block& b = blocks[node_block[id]];
  const std::vector<std::uint32_t>& cf = *b.cell_first;
  const std::uint32_t off = id - b.first;
  const auto local = static_cast<int>(std::upper_bound(cf.begin(), cf.end(), off) - cf.begin()) - 1;
  const int size = 1 << tile_log2;
  return {{b.tile.x * size + (local & (size - 1)), b.tile.y * size + (local >> tile_log2)},
          static_cast<int>(off - cf[static_cast<std::size_t>(local)])};
}

PatchGraph build_patch_graph(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
                             const CostParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("build_patch_graph: " + problem);
  if (layer.tile_log2 != map.tile_log2()) {
    throw std::invalid_argument(
        "build_patch_graph: the traversability layer has another tile size than the map");
  }
  PatchGraph g;
  g.resolution = map.resolution();
  g.tile_log2 = map.tile_log2();
  g.cost = params;
  g.revision = map.revision();
  std::vector<mapping::TileIndex> tiles;
  map.for_each_tile([&](mapping::TileIndex t, const mapping::Tile&) { tiles.push_back(t); });
  // Key order: deterministic numbering whatever the hash map's order.
  std::sort(tiles.begin(), tiles.end(), [](mapping::TileIndex a, mapping::TileIndex b) {
    return mapping::tile_key(a) < mapping::tile_key(b);
  });
  const int cells = 1 << (2 * g.tile_log2);
  std::uint32_t total = 0;
  for (const mapping::TileIndex t : tiles) {
    PatchGraph::Block b;
    b.tile = t;
    b.first = total;
    b.cell_first = std::make_shared<const std::vector<std::uint32_t>>(
        detail::cell_offsets(map.find_tile(t), cells));
    b.capacity = detail::block_capacity(b.count());
    total += b.capacity;
    g.block_of.emplace(mapping::tile_key(t), static_cast<std::uint32_t>(g.blocks.size()));
    g.blocks.push_back(std::move(b));
  }
  // Room for tiles that outgrow their blocks, so that updates rarely move the arrays.
  const std::size_t room = total + total / 4;
  g.traversability.reserve(room);
  g.centre.reserve(room);
  g.edge_target.reserve(8 * room);
  g.edge_cost.reserve(8 * room);
  g.node_block.reserve(room);
  g.local_component.reserve(room);
  g.traversability.assign(total, 0.0f);
  g.centre.assign(total, Eigen::Vector3f::Zero());
  g.edge_target.assign(8 * std::size_t{total}, PatchGraph::kNoEdge);
  g.edge_cost.assign(8 * std::size_t{total}, 0.0f);
  g.node_block.assign(total, 0);
  g.local_component.assign(total, PatchGraph::kNoComponent);
  // Tiles write disjoint id ranges: they run in parallel.
  mapping::parallel_for(
      g.blocks.size(),
      [&](std::size_t s) {
        const auto b = static_cast<std::uint32_t>(s);
        detail::clear_ids(g, g.blocks[s].first, g.blocks[s].first + g.blocks[s].capacity, b);
        if (g.blocks[s].count() == 0) return;
        const detail::TileContext ctx = detail::tile_context(g, map, layer, b);
        for (int local = 0; local < cells; ++local) detail::compute_cell(g, map, ctx, local);
        detail::label_local_components(g, b);
      },
      4);
  mapping::parallel_for(
      g.blocks.size(),
      [&](std::size_t b) { detail::collect_links(g, static_cast<std::uint32_t>(b)); }, 4);
  detail::label_global_components(g);
  return g;
}

bool PatchGraph::operator==(const PatchGraph& o) const {
  if (tile_log2 != o.tile_log2 || resolution != o.resolution) return false;
  // Targets as patches: (tile key, offset within the tile).
  auto target_of = [](const PatchGraph& g,
                      std::uint32_t v) -> std::pair<std::uint64_t, std::uint32_t> {
    if (v == kNoEdge) return {0, kNoEdge};
    const Block& b = g.blocks[g.node_block[v]];
    return {mapping::tile_key(b.tile), v - b.first};
  };
  std::unordered_map<std::uint32_t, std::uint32_t> a_to_b, b_to_a;
  auto same_tiles = [](const PatchGraph& a, const PatchGraph& b) {
    for (const Block& x : a.blocks) {
      if (x.count() == 0) continue;
      const auto it = b.block_of.find(mapping::tile_key(x.tile));
      if (it == b.block_of.end() || *b.blocks[it->second].cell_first != *x.cell_first) return false;
    }
    return true;
  };
  if (!same_tiles(*this, o) || !same_tiles(o, *this)) return false;
  for (const Block& x : blocks) {
    if (x.count() == 0) continue;
    const Block& y = o.blocks[o.block_of.at(mapping::tile_key(x.tile))];
    for (std::uint32_t k = 0; k < x.count(); ++k) {
      const std::uint32_t u = x.first + k, v = y.first + k;
      if (traversability[u] != o.traversability[v] || centre[u] != o.centre[v]) return false;
      for (std::size_t e = 0; e < 8; ++e) {
        if (target_of(*this, edge_target[8 * std::size_t{u} + e]) !=
                target_of(o, o.edge_target[8 * std::size_t{v} + e]) ||
            (edge_target[8 * std::size_t{u} + e] != kNoEdge &&
             edge_cost[8 * std::size_t{u} + e] != o.edge_cost[8 * std::size_t{v} + e])) {
          return false;
        }
      }
      const std::uint32_t cu = component(u), cv = o.component(v);
      if ((cu == kNoComponent) != (cv == kNoComponent)) return false;
      if (cu == kNoComponent) continue;
      if (a_to_b.emplace(cu, cv).first->second != cv || b_to_a.emplace(cv, cu).first->second != cu)
        return false;
    }
  }
  return true;
}

}  // namespace strata::planning
