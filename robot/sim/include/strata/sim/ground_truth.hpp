#pragma once
/// @file The ground-truth MLS map of a world, for coverage and map-error metrics.

#include <Eigen/Geometry>
#include <optional>
#include <strata/mapping/mls_map.hpp>
#include <strata/sim/ray_caster.hpp>
#include <string>

namespace strata::sim {

struct GroundTruthParams {
  mapping::MlsParams map;    ///< Resolution, tile size, gap and vertical threshold.
  int samples_per_side = 3;  ///< Vertical rays per cell side (1-64); the centre is one.
  float variance = 1e-4f;    ///< Variance given to every patch [m^2].
  /// Region to map (x, y) [m]; default: the world's bounding box.
  std::optional<Eigen::AlignedBox2d> region;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const GroundTruthParams& params);

/// The most cells a ground truth maps (5e7: a 700 x 700 m region at 0.1 m, 70 x 70 m at 1 cm);
/// more would take hours and tens of GB.
constexpr double kMaxGroundTruthCells = 5e7;

/// The MLS map a perfect sensor would build. Per cell, a vertical ray at the centre finds every
/// solid along it (entry through an upward face, exit through a downward one; an open surface
/// is a solid of zero thickness); solids closer than `gap` form one surface group, and each
/// group becomes one patch. Further rays across the cell and 5 % beyond its edges
/// (samples_per_side^2) find the tops of
/// the surfaces within each group's span: when they spread over more than vertical_threshold
/// the cell holds a vertical structure there and the patch is vertical (mean = highest top,
/// depth = spread, e.g. a wall from its top down to the floor); otherwise it is horizontal at
/// the centre ray's top. Undersides are not patches. Runs on all cores.
/// @throws std::invalid_argument when validate(params) reports a problem, or the region holds
/// more than kMaxGroundTruthCells cells.
mapping::MlsMap ground_truth_map(const RayCaster& world, const GroundTruthParams& params = {});

}  // namespace strata::sim
