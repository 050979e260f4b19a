#include <algorithm>
#include <stdexcept>
#include <strata/planning/dijkstra.hpp>
#include <strata/planning/travel_costs.hpp>
#include <string>

namespace strata::planning {

TravelCosts travel_costs(const PatchGraph& graph, const mapping::PatchRef& source) {
  const auto s = graph.node(source);
  if (!s) {
    throw std::invalid_argument("travel_costs: the source (cell " + std::to_string(source.cell.x) +
                                ", " + std::to_string(source.cell.y) + ", patch " +
                                std::to_string(source.index) + ") is not a patch of the graph");
  }
  DijkstraResult d = dijkstra(graph, *s);
  TravelCosts t;
  t.revision_ = graph.revision;
  t.source_ = source;
  t.source_traversable_ = graph.traversable(*s);
  t.reached_ = d.settled;
  t.tile_log2_ = graph.tile_log2;
  t.blocks_ = graph.blocks;
  t.block_of_ = graph.block_of;
  t.node_block_ = graph.node_block;
  t.cost_ = std::move(d.cost);
  t.parent_ = std::move(d.parent);
  return t;
}

std::int64_t TravelCosts::id_of(const mapping::PatchRef& ref) const {
  const mapping::TileIndex t{ref.cell.x >> tile_log2_, ref.cell.y >> tile_log2_};
  const auto it = block_of_.find(mapping::tile_key(t));
  if (it == block_of_.end() || ref.index < 0) return -1;
  const PatchGraph::Block& b = blocks_[it->second];
  const std::int32_t mask = (1 << tile_log2_) - 1;
  const auto local =
      static_cast<std::size_t>(((ref.cell.y & mask) << tile_log2_) | (ref.cell.x & mask));
  const std::vector<std::uint32_t>& cf = *b.cell_first;
  if (static_cast<std::uint32_t>(ref.index) >= cf[local + 1] - cf[local]) return -1;
  return static_cast<std::int64_t>(b.first) + cf[local] + static_cast<std::uint32_t>(ref.index);
}

mapping::PatchRef TravelCosts::ref_of(std::uint32_t id) const {
  const PatchGraph::Block& b = blocks_[node_block_[id]];
  const std::vector<std::uint32_t>& cf = *b.cell_first;
  const std::uint32_t off = id - b.first;
  const auto local = static_cast<int>(std::upper_bound(cf.begin(), cf.end(), off) - cf.begin()) - 1;
  const int size = 1 << tile_log2_;
  return {{b.tile.x * size + (local & (size - 1)), b.tile.y * size + (local >> tile_log2_)},
          static_cast<int>(off - cf[static_cast<std::size_t>(local)])};
}

double TravelCosts::cost(const mapping::PatchRef& goal) const {
  const std::int64_t id = id_of(goal);
  return id < 0 ? kUnreachable : cost_[static_cast<std::size_t>(id)];
}

std::vector<mapping::PatchRef> TravelCosts::path(const mapping::PatchRef& goal) const {
  std::vector<mapping::PatchRef> p;
  const std::int64_t id = id_of(goal);
  if (id < 0 || !(cost_[static_cast<std::size_t>(id)] < kUnreachable)) return p;
  for (std::int64_t v = id; v >= 0; v = parent_[static_cast<std::size_t>(v)]) {
    p.push_back(ref_of(static_cast<std::uint32_t>(v)));
  }
  std::reverse(p.begin(), p.end());
  return p;
}

}  // namespace strata::planning
