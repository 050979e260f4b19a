#pragma once
// The explored rule and the stagnation bookkeeping of one patch (DESIGN.md section 5), shared by
// the incremental and the full path of ExplorationLayer so that both give the same answer.

#include <algorithm>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/exploration/frontier_clusters.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/patch_index.hpp>
#include <strata/mapping/patch_math.hpp>

namespace strata::exploration::detail {

/// Neighbours of flat patch i that exist (all tiles indexed).
inline int indexed_neighbours(const mapping::PatchIndex& index, std::size_t i) {
  int n = 0;
  for (const std::int32_t nb : index.neighbours[i]) n += nb != mapping::kNoNeighbour;
  return n;
}

/// A face whose top is hidden: a vertical patch with a thin neighbour (a surface or a slab) whose
/// top lies more than kViewRaise above its own, as the abutment's face at a ramp's end, seen from
/// the road under the plank, whose top is the plank's underside. Scans from below never improve
/// it; one from the ground above does, so it does not stagnate (and its frontier is looked at
/// from that ground, frontier_view_height). A wall's top beside a higher part of the same wall
/// is no such face: its neighbours are deep.
inline bool hidden_top(const mapping::MlsMap& map, const mapping::PatchRef& ref) {
  const mapping::Patch& p = map.patches(ref.cell)[ref.index];
  if (!p.is_vertical()) return false;
  for (const auto& nb : mapping::neighbours8(map, ref)) {
    if (!nb) continue;
    const mapping::Patch& q = map.patches(nb->cell)[nb->index];
    if (q.depth <= mapping::kThinPatchDepth && q.mean > p.mean + static_cast<float>(kViewRaise)) {
      return true;
    }
  }
  return false;
}

/// A surface whose top is unknown (mapping::top_unknown) beside a thin patch whose top is known:
/// the part of a ramp or a deck not yet seen from above where it continues the part that was,
/// as the upper part of a ramp seen from its foot. However well its underside is measured it is
/// not explored, so it is a frontier, and the robot goes up to look. A ceiling or a table seen
/// from below borders no such patch (a wall's top is deep, the floor far below) and is judged
/// as any patch; so is an edge (fewer than 8 neighbours): the cell beside a plank holds its side
/// face, whose top no look from above finds better than the plank's cells do.
inline bool unknown_top_beside_known_ground(const mapping::MlsMap& map,
                                            const mapping::PatchRef& ref) {
  if (!mapping::top_unknown(map, ref)) return false;
  const auto neighbours = mapping::neighbours8(map, ref);
  for (const auto& nb : neighbours) {
    if (!nb) return false;
  }
  for (const auto& nb : neighbours) {
    if (map.patches(nb->cell)[nb->index].depth <= mapping::kThinPatchDepth &&
        !mapping::top_unknown(map, *nb)) {
      return true;
    }
  }
  return false;
}

/// Explored: 8 neighbours and entropy (paper eq. 2) below the threshold, or stagnated (unless its
/// top is hidden, hidden_top); never a surface whose unknown top continues known ground
/// (unknown_top_beside_known_ground).
inline bool is_explored(const mapping::Patch& p, int neighbours, const PatchHistory& h,
                        const FrontierParams& params, bool top_hidden, bool unknown_top) {
  if (unknown_top) return false;
  if (neighbours == 8 && mapping::patch_entropy(p.variance) < params.explored_entropy) return true;
  return !top_hidden && params.stagnation_observations > 0 &&
         h.stagnation >= params.stagnation_observations;
}

/// One observation of patch `p`, which now has `neighbours` neighbours; `first` when the patch
/// is new. Improvement: more neighbours than ever before, or an entropy that fell by
/// min_entropy_decrease below its lowest yet while that was still at or above explored_entropy.
inline void observe(PatchHistory& h, bool first, const mapping::Patch& p, int neighbours,
                    const FrontierParams& params) {
  const double entropy = mapping::patch_entropy(p.variance);
  if (first) {
    h = PatchHistory{};
  } else {
    const bool more_neighbours = neighbours > h.neighbours;
    const bool lower_entropy =
        h.entropy >= params.explored_entropy &&
        entropy <= static_cast<double>(h.entropy) - params.min_entropy_decrease;
    h.stagnation = more_neighbours || lower_entropy
                       ? std::uint8_t{0}
                       : static_cast<std::uint8_t>(std::min(255, h.stagnation + 1));
  }
  // The best so far, not the last: a count that goes 4, 5, 4, 5 as a wall's top is measured a
  // little higher or lower would otherwise restart the count at every 5, and the wall stay a
  // frontier that no scan improves, for the robot to chase to the end of the run.
  h.entropy =
      first ? static_cast<float>(entropy) : std::min(h.entropy, static_cast<float>(entropy));
  h.neighbours =
      static_cast<std::uint8_t>(first ? neighbours : std::max<int>(h.neighbours, neighbours));
  h.observations = static_cast<std::uint16_t>(std::min(65535, h.observations + 1));
}

}  // namespace strata::exploration::detail
