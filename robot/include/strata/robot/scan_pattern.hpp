#pragma once
/// @file The 3D scan pattern of a pan-tilt laser: the joint positions of each laser line.

#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/robot/robot_model.hpp>
#include <string>
#include <vector>

namespace strata::robot {

/// Joint positions one laser line is taken at [rad].
struct LineCommand {
  double pan = 0.0;
  double tilt = 0.0;
};

/// The paper's pattern (data::TiltScanPattern: pan_count pan angles 2 pi / pan_count apart, tilt
/// from tilt_min to tilt_max in tilt_step) with beams, field of view and range taken from the
/// robot's laser.
data::TiltScanPattern scan_pattern_for(const LaserSpec& laser, data::TiltScanPattern pattern = {});

/// Empty when the robot can scan `pattern`, otherwise a one-line reason: a tilt outside the
/// tilt joint's limits, or a pan angle that no turn by a multiple of 2 pi brings inside them.
std::string validate(const data::TiltScanPattern& pattern, const RobotModel& model);

/// The lines of the pattern, pan-major then tilt (the order of data::tilt_scan_directions).
/// Pan angles are wrapped by multiples of 2 pi into the pan joint's limits.
/// @throws std::invalid_argument when validate(pattern, model) reports a problem.
std::vector<LineCommand> scan_lines(const data::TiltScanPattern& pattern, const RobotModel& model);

}  // namespace strata::robot
