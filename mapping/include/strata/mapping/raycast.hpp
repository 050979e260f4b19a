#pragma once
/// @file Ray casting through the MLS map: first patch hit and unknown cells crossed.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <strata/mapping/cell_index.hpp>
#include <strata/mapping/mls_map.hpp>
#include <string>
#include <vector>

namespace strata::mapping {

struct RaycastParams {
  double max_range = 30.0;  ///< [m]
  double horizontal_thickness =
      0.05;  ///< A horizontal patch is a slab this thick under its top [m].
  /// Walk to the hit or max range counting unknown cells. Off, the walk also ends as soon as no
  /// patch can be hit any more (above the highest top going up, past the map going away).
  bool count_unknown = true;
  /// The lowest patch of a cell, when vertical, reaches this much further down [m]: a wall whose
  /// foot was hidden (behind a bench, say) is taken to stand on the ground, so that a ray cannot
  /// pass under it into the unknown space behind the wall. A bridge deck's face hangs higher
  /// above the road than this, so rays still pass under the deck.
  double vertical_foot = 0.5;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const RaycastParams& params);

struct RayHit {
  CellIndex cell;
  int patch = 0;          ///< Index of the patch in its cell (sorted by height).
  double distance = 0.0;  ///< Along the ray from the origin [m].
};

struct RaycastResult {
  std::optional<RayHit> hit;        ///< First patch the ray meets within max_range.
  std::uint32_t unknown_cells = 0;  ///< Cells holding no patch that the ray crossed before it.
  std::uint32_t cells_visited = 0;  ///< Cells the walk stepped through (work done).
  /// RaycastGrid::cast only, with a hit: the patch hit (valid while the map is unchanged) and its
  /// dense number RaycastGrid::patch_id(hit->cell, hit->patch); the walk knows both at the hit,
  /// where looking them up again costs a tenth of a gain evaluation. raycast(): null and -1.
  const Patch* hit_patch = nullptr;
  std::int64_t hit_patch_id = -1;
};

/// Casts a ray from `origin` [m] along `direction` (any length > 0) through the map.
///
/// Amanatides-Woo traversal of the 2D cells under the ray; in each cell the height interval the
/// ray covers there is tested against the patches' spans [mean - depth, mean] (horizontal ones as
/// slabs of `horizontal_thickness`, a cell's lowest vertical patch down to vertical_foot below its
/// bottom), so a ray that passes under a bridge deck does not hit it.
/// Unknown cells beyond the map's tiles are counted without being visited. Cells whose ray
/// interval is a single point (exact corner crossings) may be counted as either neighbour.
/// @param unknown if not null, receives every unknown cell crossed (the walk then visits them).
/// @throws std::invalid_argument on a non-finite origin, a zero direction, bad params, or an
/// origin or ray end (at max_range) beyond the map's range (mapping/map_range.hpp).
RaycastResult raycast(const MlsMap& map, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction, const RaycastParams& params = {},
                      std::vector<CellIndex>* unknown = nullptr);

}  // namespace strata::mapping
