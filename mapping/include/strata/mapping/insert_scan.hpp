#pragma once
/// @file Inserting a whole 3D scan into the MLS map.

#include <cstddef>
#include <strata/data/scan.hpp>
#include <strata/mapping/cell_index.hpp>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/mls_map.hpp>
#include <string>
#include <vector>

namespace strata::mapping {

/// Range-dependent height noise of a laser point: var_m(r) = sigma_range^2 + (sigma_angle r)^2.
struct SensorNoise {
  double sigma_range = 0.01;   ///< Range noise [m] (the SICK LMS's 1 cm).
  double sigma_angle = 0.001;  ///< Beam pointing noise [rad]; its effect grows with range.

  double variance(double range) const {
    return sigma_range * sigma_range + (sigma_angle * range) * (sigma_angle * range);
  }
};

struct InsertParams {
  double min_range = 0.0;  ///< Closer points are dropped [m].
  double max_range = 1e9;  ///< Points this far or farther are dropped [m].
  /// A point beyond this in the map frame is an error [m].
  double max_abs_coordinate = kMaxAbsCoordinate;
  SensorNoise noise;
  bool record_delta = true;  ///< Fill InsertStats::delta (off: its cells stay empty).
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const InsertParams& params);

struct InsertStats {
  std::size_t inserted = 0;           ///< Points that went into the map.
  std::size_t dropped_nonfinite = 0;  ///< NaN or Inf coordinates.
  std::size_t dropped_range = 0;      ///< Outside [min_range, max_range).
  std::size_t dropped_cell_full = 0;  ///< Cell already held the maximum number of patches.
  /// The change: each cell that received a point, once, with how its patches moved. The map's
  /// revision rises by one when any point went in (base_revision == revision otherwise).
  MapDelta delta;
};

/// Inserts `scan` (points in the sensor frame, posed by scan.T_world_sensor) into `map`.
/// Points are grouped by cell and each cell's points go in from the lowest up, which makes the
/// result independent of point order and lets walls grow as one patch (see insert_height).
/// An empty scan is a no-op.
/// @throws std::invalid_argument when the params are invalid, the pose is not finite, or a point
/// lands beyond max_abs_coordinate or, in x or y, beyond the map's range
/// (mapping/map_range.hpp); the map is left unchanged then.
InsertStats insert_scan(MlsMap& map, const data::Scan& scan, const InsertParams& params = {});

}  // namespace strata::mapping
