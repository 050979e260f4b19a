#pragma once
/// @file Neighbour relation across levels: how multi-level terrain stays apart.

#include <array>
#include <optional>
#include <strata/mapping/cell_index.hpp>
#include <strata/mapping/mls_map.hpp>

namespace strata::mapping {

/// A patch by its cell and its index within the cell.
struct PatchRef {
  CellIndex cell;
  int index = 0;
  bool operator==(const PatchRef& o) const { return cell == o.cell && index == o.index; }
};

/// The 8 cell offsets in the order neighbours8 reports them (counter-clockwise from +x).
inline constexpr std::array<std::array<int, 2>, 8> kNeighbourOffsets{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

/// Index of the patch of `patches` whose top is closest to z, if within `tolerance` [m] (ties: the
/// higher patch). The one rule behind neighbours, a robot's level and a planner's states.
std::optional<int> closest_level(PatchRange patches, float z, float tolerance);

/// The neighbour of patch `p` in cell `other`: its patch whose top is closest to p's top, if
/// within params().max_neighbour_dz; otherwise none. The deck of a bridge is therefore not a
/// neighbour of the road beneath it.
std::optional<int> neighbour_in(const MlsMap& map, const Patch& p, CellIndex other);

/// Neighbours of `ref` in the 8 surrounding cells, in kNeighbourOffsets order.
std::array<std::optional<PatchRef>, 8> neighbours8(const MlsMap& map, PatchRef ref);

/// How many of the 8 neighbours exist.
int neighbour_count(const MlsMap& map, PatchRef ref);

/// Neighbouring tops this close are level [m]: the robot's step (TraversabilityParams::max_step's
/// default); a 14-degree ramp rises 0.035 m per diagonal cell.
inline constexpr float kLevelTops = 0.1f;
/// A patch at most this deep is a surface or a slab [m]: a deck or a ramp's plank seen from above
/// and below is one vertical patch 0.2 m deep, a wall is metres deep.
inline constexpr float kThinPatchDepth = 0.5f;

/// A surface over another level of its cell (a deck over the road, a ramp's plank, a table)
/// whose top was seen only from below (Patch::top_seen_from_below): what the map holds is its
/// underside, or a slope's face seen from below its height, and what lies on top is unknown.
/// The lowest patch of a cell and deep patches (walls) are never such a surface.
inline bool top_unknown(const MlsMap& map, PatchRef ref) {
  if (ref.index == 0) return false;
  const Patch& p = map.patches(ref.cell)[ref.index];
  return p.top_seen_from_below() && p.depth <= kThinPatchDepth;
}

}  // namespace strata::mapping
