#pragma once
/// @file The graph of traversable patches with the step costs of paper eq. (1), stored tile by
/// tile so that a map delta updates only the region it touched (DESIGN.md 2, "Revisions and
/// deltas").

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/step_cost.hpp>
#include <unordered_map>
#include <vector>

namespace strata::planning {

/// Nodes are the map's patches. Each map tile owns a block of node ids [first, first +
/// capacity); its patches take the first ids of the block, cell by cell, lowest first, and ids
/// past them are unused (no edges, traversability 0). Node p has up to 8 edges, one per
/// direction kNeighbourOffsets[k]: to its neighbour p' (DESIGN.md 2) when both are traversable
/// (t > 0) and the step is within max_step, with cost c(p, p') of paper eq. (1).
/// A value type; ids stay valid until the next update, patch refs are the stable names.
struct PatchGraph {
  static constexpr std::uint32_t kNoEdge = 0xffffffffu;
  static constexpr std::uint32_t kNoComponent = 0xffffffffu;

  struct Block {
    mapping::TileIndex tile;
    std::uint32_t first = 0;     ///< Node id of the tile's first patch.
    std::uint32_t capacity = 0;  ///< Ids reserved for the tile.
    /// Per cell of the tile (y * size + x) the offset of its first patch; cells + 1 entries.
    /// Shared, never modified: a renumbered tile gets a new vector.
    std::shared_ptr<const std::vector<std::uint32_t>> cell_first;
    std::uint32_t components = 0;      ///< Local components of the tile's traversable nodes.
    std::uint32_t component_base = 0;  ///< Their first slot in component_root.
    std::uint32_t traversable = 0;     ///< Traversable nodes of the tile.
    /// (local component, other block, its local component) for each pair an edge across the
    /// tile's border joins; sorted, unique.
    std::vector<std::array<std::uint32_t, 3>> links;
    std::uint32_t count() const { return cell_first->back(); }
  };

  std::vector<Block> blocks;
  std::unordered_map<std::uint64_t, std::uint32_t> block_of;  ///< tile_key -> index in blocks

  // Per node id (all of size nodes()).
  std::vector<float> traversability;       ///< t (0: not traversable or unused id).
  std::vector<Eigen::Vector3f> centre;     ///< Cell centre at the patch top [m], map frame.
  std::vector<std::uint32_t> edge_target;  ///< 8 per node (k-th: direction k), kNoEdge if none.
  std::vector<float> edge_cost;            ///< 8 per node, paper eq. (1).
  std::vector<std::uint32_t> node_block;   ///< Block of each id.
  std::vector<std::uint32_t>
      local_component;  ///< Within the block; kNoComponent if not traversable.
  /// Per (block, local component) slot: the label of its component in the whole graph.
  std::vector<std::uint32_t> component_root;

  double resolution = 0.1;
  int tile_log2 = 5;
  CostParams cost;
  std::uint64_t revision = 0;  ///< Map revision the graph reflects.
  std::size_t traversable_nodes = 0;

  /// Size of the id range (patches plus unused ids).
  std::size_t nodes() const { return traversability.size(); }
  /// Node of a patch; nullopt when the patch is not in the graph.
  std::optional<std::uint32_t> node(const mapping::PatchRef& ref) const;
  /// Patch of a used node id.
  mapping::PatchRef ref(std::uint32_t node) const;
  /// Connected component (edges taken both ways) of a traversable node, kNoComponent otherwise:
  /// nodes in different components can never reach each other.
  std::uint32_t component(std::uint32_t node) const {
    const std::uint32_t c = local_component[node];
    return c == kNoComponent ? kNoComponent
                             : component_root[blocks[node_block[node]].component_base + c];
  }
  bool traversable(std::uint32_t node) const { return traversability[node] > 0.0f; }

  /// Same patches with the same traversability, centres and edges (targets compared as patches,
  /// costs exactly) and the same partition into components. Node numbering, unused ids and
  /// revisions may differ: a graph updated from deltas equals one built from scratch.
  bool operator==(const PatchGraph& other) const;
  bool operator!=(const PatchGraph& other) const { return !(*this == other); }
};

/// Builds the graph of `map` with the traversability `layer` (computed for this map).
/// @throws std::invalid_argument on invalid params or a layer that does not cover the map.
PatchGraph build_patch_graph(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
                             const CostParams& params = {});

/// How much the nodes of one cell changed in an update.
struct CellChange {
  mapping::CellIndex cell;
  float traversability =
      0.0f;             ///< Largest change of t of a patch (infinite: patches came or went).
  float height = 0.0f;  ///< Largest change of a patch top [m] (infinite likewise).
};

/// What update_patch_graph did.
struct GraphUpdate {
  bool full = false;  ///< Rebuilt from scratch (a full delta or a missed revision).
  std::size_t nodes_recomputed = 0;
  std::size_t tiles_renumbered = 0;
  bool compacted = false;           ///< Numbered afresh, the unused ids of moved blocks dropped.
  std::vector<CellChange> changes;  ///< Cells whose nodes changed at all (not when full).
};

/// Brings `graph` (reflecting an earlier revision of `map`) up to date after the change `delta`,
/// with `layer` already updated for it (update_traversability). Recomputes the nodes within
/// change_reach(trav) + 1 cells of the touched ones (traversability changes within
/// change_reach, an edge reads its neighbour), renumbers the tiles whose patch counts changed (old
/// patch indices map through the delta, so no id survives a merge) and relabels components. A delta
/// that does not follow graph.revision, or a full one, rebuilds the graph. The result equals
/// build_patch_graph(map, layer, graph.cost).
/// @throws std::logic_error when `layer` does not reflect map.revision().
GraphUpdate update_patch_graph(PatchGraph& graph, const mapping::MlsMap& map,
                               const mapping::TraversabilityMap& layer,
                               const mapping::MapDelta& delta,
                               const mapping::TraversabilityParams& trav = {});

}  // namespace strata::planning
