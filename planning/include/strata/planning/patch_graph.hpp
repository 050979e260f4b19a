#pragma once
/// @file The graph of traversable patches with the step costs of paper eq. (1).

#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/patch_index.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/step_cost.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace strata::planning {

/// Nodes are the map's patches (numbered as in `index`); an edge p -> p' joins a patch to its
/// neighbour p' (DESIGN.md section 2) when both are traversable (t > 0) and the step is within
/// max_step. Edges are stored compressed: node i's edges are [edge_begin[i], edge_begin[i + 1]).
struct PatchGraph {
  mapping::PatchIndex index;
  std::vector<float> traversability;     ///< t per node (0: not traversable, no edges).
  std::vector<Eigen::Vector3f> centre;   ///< Cell centre at the patch top [m].
  std::vector<std::uint32_t> edge_begin;
  std::vector<std::uint32_t> edge_target;
  std::vector<float> edge_cost;
  /// Weakly connected component of each node (edges taken both ways): nodes in different
  /// components can never reach each other.
  std::vector<std::uint32_t> component;
  double resolution = 0.1;

  std::size_t nodes() const { return index.size(); }
  /// Node of a patch, or nullopt when the patch does not exist.
  std::optional<std::uint32_t> node(const mapping::PatchRef& ref, int tile_log2) const;
};

/// Builds the graph of `map` with the traversability `layer` (computed for this map).
/// @throws std::invalid_argument on invalid params or a layer that does not cover the map.
PatchGraph build_patch_graph(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
                             const CostParams& params = {});

}  // namespace strata::planning
