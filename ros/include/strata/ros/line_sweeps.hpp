#pragma once
/// @file Where the 3D scans of a tilting laser begin in a stream of its lines (the bag source's
/// sweep rule, BagSourceOptions::max_line_gap).

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace strata::ros {

/// One laser line: its stamp and the laser's orientation in the base frame.
struct LineOrientation {
  double stamp = 0.0;  ///< [s]
  double pan = 0.0;    ///< Yaw of the laser's x axis in the base frame [rad].
  double tilt = 0.0;   ///< Pitch of that axis, positive down (a tilt about y) [rad].
};

/// The pan and tilt of a laser at R_base_laser.
LineOrientation line_orientation(const Eigen::Matrix3d& R_base_laser, double stamp);

/// The indices of the lines (in stamp order) at which a 3D scan begins; the first is 0 when there
/// are lines. A scan begins where the gap to the previous line exceeds `max_line_gap` [s], and
/// where a tilt sweep begins (the first line whose tilt moves against the sweep so far; the
/// direction of a sweep is that of its first tilt change) whose pan and direction the current
/// scan has already swept (pans within `pan_tolerance` rad are the same).
std::vector<std::size_t> scan_starts(const std::vector<LineOrientation>& lines, double max_line_gap,
                                     double pan_tolerance = 0.035);

}  // namespace strata::ros
