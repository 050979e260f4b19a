#pragma once
/// @file Travel costs from the robot's patch to every patch at once (DESIGN.md 4): one Dijkstra
/// per exploration decision, then the cost and the patch path to any number of goals.

#include <cstdint>
#include <limits>
#include <strata/mapping/neighbours.hpp>
#include <strata/planning/patch_graph.hpp>
#include <unordered_map>
#include <vector>

namespace strata::planning {

/// The cheapest costs (paper eq. 1 summed along the path) from one source patch to all patches
/// of a patch graph. A value type that keeps its own copy of the graph's numbering, so it stays
/// usable (describing the map revision it was computed for) after the graph or the map change.
class TravelCosts {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  /// Nothing reachable.
  TravelCosts() = default;

  /// Map revision of the graph the costs were computed on.
  std::uint64_t revision() const { return revision_; }
  const mapping::PatchRef& source() const { return source_; }
  /// False when the source patch is not traversable: then nothing else is reachable.
  bool source_traversable() const { return source_traversable_; }

  /// Cost to `goal` [m-equivalent of eq. 1]; kUnreachable when no path leads there or the patch
  /// was not in the graph. 0 at the source.
  double cost(const mapping::PatchRef& goal) const;
  bool reachable(const mapping::PatchRef& goal) const { return cost(goal) < kUnreachable; }
  /// Patches from the source to `goal`, both included; empty when unreachable.
  std::vector<mapping::PatchRef> path(const mapping::PatchRef& goal) const;
  /// Patches reachable from the source (itself included).
  std::size_t reachable_count() const { return reached_; }

 private:
  friend TravelCosts travel_costs(const PatchGraph& graph, const mapping::PatchRef& source);
  std::int64_t id_of(const mapping::PatchRef& ref) const;
  mapping::PatchRef ref_of(std::uint32_t id) const;

  std::uint64_t revision_ = 0;
  mapping::PatchRef source_;
  bool source_traversable_ = false;
  std::size_t reached_ = 0;
  int tile_log2_ = 5;
  std::vector<PatchGraph::Block> blocks_;  // the numbering (cell offsets are shared, immutable)
  std::unordered_map<std::uint64_t, std::uint32_t> block_of_;
  std::vector<std::uint32_t> node_block_;
  std::vector<double> cost_;
  std::vector<std::int32_t> parent_;
};

/// One Dijkstra from `source` over `graph`.
/// @throws std::invalid_argument when `source` is not a patch of the graph.
TravelCosts travel_costs(const PatchGraph& graph, const mapping::PatchRef& source);

}  // namespace strata::planning
