#pragma once
/// @file Finding the patch a user means by a position, and the nearest one that would do.

#include <Eigen/Core>
#include <optional>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/traversability.hpp>

namespace strata::planning {

/// The patch at (x, y): with z, the one whose top is closest to z; without, the lowest
/// traversable one, else the lowest. nullopt when the cell is unknown.
/// @throws std::invalid_argument when (x, y, z) is not finite or beyond the map's range.
std::optional<mapping::PatchRef> locate_patch(const mapping::MlsMap& map,
                                              const mapping::TraversabilityMap& layer, double x,
                                              double y, std::optional<double> z = std::nullopt);

/// Centre (x, y, top) of the traversable patch nearest to (x, y) within `max_radius` [m].
/// @throws std::invalid_argument when (x, y) is not finite, or the search would leave the map's
/// range.
std::optional<Eigen::Vector3d> nearest_traversable(const mapping::MlsMap& map,
                                                   const mapping::TraversabilityMap& layer,
                                                   double x, double y, double max_radius = 50.0);

}  // namespace strata::planning
