#pragma once
/// @file The insertion rules of one cell of the MLS map (DESIGN.md section 2).

#include <strata/mapping/mls_params.hpp>
#include <strata/mapping/patch.hpp>
#include <vector>

namespace strata::mapping {

/// A cell holds at most this many patches (with gap 0.3 m that is over 76 m of distinct levels).
inline constexpr int kMaxPatchesPerCell = 255;

/// Inserts one height measurement z [m] with variance var_m [m^2] into a cell's patches, which
/// are sorted by height and have disjoint spans more than `gap` apart; both stay true.
///
/// - The patch whose span [bottom, top] widened by `gap` contains z (the nearest, if several)
///   takes the measurement; none: a new horizontal patch (mean z, variance var_m).
/// - Horizontal patch, |z - mu| <= 3 sqrt(sigma^2 + var_m): Kalman update.
/// - Otherwise the span widens to include z. Past `vertical_threshold` the patch turns vertical
///   (top = highest point seen, with that point's variance; depth = extent). A horizontal patch
///   that stays within the threshold keeps being a height estimate: DESIGN.md leaves its update
///   open, and we fuse z with its variance inflated to put it on the 3-sigma gate, so that one
///   outlier moves the mean a little and the variance still falls.
/// - Vertical patch: z above the top raises it, below the bottom deepens it, inside near the top
///   (3-sigma gate) refines the top by Kalman update keeping the bottom.
/// - Patches whose spans come within `gap` of each other then merge.
/// - `from_above`: the sensor stood higher than z. A new patch from below, or a point from below
///   that raises a patch's top by more than kLevelTops, marks the top seen from below
///   (Patch::top_seen_from_below); a point from above within kLevelTops of the top clears it.
///
/// @return false when the cell already holds kMaxPatchesPerCell patches and z fitted none.
bool insert_height(std::vector<Patch>& patches, float z, float var_m, const MlsParams& params,
                   bool from_above = true);

/// Merges `lower` and `upper` (upper has the higher top): the top, its Gaussian and whether it
/// was seen from below come from `upper`, the bottom is the lower of both bottoms, counts add.
Patch merge_patches(const Patch& lower, const Patch& upper, const MlsParams& params);

}  // namespace strata::mapping
