#pragma once
/// @file The beam directions of a tilting 2D laser: a 3D scan assembled from laser lines.

#include <Eigen/Core>
#include <vector>

namespace strata::data {

/// The paper's scan pattern: the laser line (beams over `field_of_view` in the laser's x-y plane)
/// is tilted about the laser's y axis from `tilt_min` to `tilt_max`, at `pan_count` pan angles
/// equally spaced about z. Defaults: 4 x 81 x 181 = 58,644 beams.
struct TiltScanPattern {
  int pan_count = 4;                     ///< Pan angles, 2 pi / pan_count apart.
  double tilt_min = -40.0 * M_PI / 180;  ///< [rad]
  double tilt_max = 40.0 * M_PI / 180;   ///< [rad]
  double tilt_step = 1.0 * M_PI / 180;   ///< [rad]
  int beams = 181;                       ///< Beams per laser line.
  double field_of_view = M_PI;           ///< Angle the beams of one line span [rad].
  double max_range = 30.0;               ///< [m]
};

/// Number of tilt steps of the pattern (both ends included).
int tilt_steps(const TiltScanPattern& pattern);

/// Unit beam directions in the sensor frame, pan-major, then tilt, then beam.
/// @throws std::invalid_argument on a pattern with no beams or a non-positive step.
std::vector<Eigen::Vector3f> tilt_scan_directions(const TiltScanPattern& pattern);

}  // namespace strata::data
