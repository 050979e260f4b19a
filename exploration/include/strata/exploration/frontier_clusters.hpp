#pragma once
/// @file Frontier patches grouped by the neighbour relation (DESIGN.md section 5): small groups
/// are dropped so that exploration ends reliably (paper section 3.1).

#include <Eigen/Core>
#include <cstddef>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/exploration/frontier_params.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <vector>

namespace strata::exploration {

struct FrontierCluster {
  /// Ordered as ExplorationLayer::frontier_patches orders them.
  std::vector<mapping::PatchRef> patches;
  /// Mean of the patches' cell centres at their tops, map frame [m].
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

struct FrontierClusters {
  /// Clusters of at least min_frontier_cluster patches, largest first (ties: the one whose first
  /// patch comes first).
  std::vector<FrontierCluster> clusters;
  std::size_t dropped_clusters = 0;  ///< Smaller clusters left out.
  std::size_t dropped_patches = 0;   ///< Their patches.

  std::size_t patches() const;  ///< Patches in the kept clusters.
};

/// The height a viewpoint looks at frontier patch `ref` at [m]: its top, or for a vertical patch
/// (a face) the top of its highest explored neighbour where that lies more than kViewRaise above.
/// The frontier at the end of a ramp seen from the road is the abutment's face under the ramp's
/// plank, its top the plank's underside (where the face was hidden, not a surface); what lies
/// beyond it (the deck) is on the level of the ramp's top, and beams from the face's top, or a
/// line of sight to it, run into the ramp a cell before it. A horizontal frontier (the floor
/// beside a crate) is looked at where it is.
double frontier_view_height(const mapping::MlsMap& map, const ExplorationLayer& layer,
                            const mapping::PatchRef& ref);
/// Rises of an explored neighbour over a frontier that frontier_view_height ignores [m]: well
/// above a floor's noise, so that on flat ground the view height is the frontier's own top.
constexpr double kViewRaise = 0.05;

/// Connected components of the frontier patches of `layer` under the neighbour relation of
/// `map` (mapping::neighbours8, taken both ways), keeping those of at least
/// params.min_frontier_cluster patches. `layer` must reflect `map`.
/// @throws std::invalid_argument when validate(params) reports a problem.
FrontierClusters cluster_frontiers(const mapping::MlsMap& map, const ExplorationLayer& layer,
                                   const FrontierParams& params = {});

}  // namespace strata::exploration
