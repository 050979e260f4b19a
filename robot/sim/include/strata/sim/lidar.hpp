#pragma once
/// @file The pan-tilt laser simulated in a world, line by line.

#include <cstdint>
#include <strata/data/scan.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/ray_caster.hpp>
#include <vector>

namespace strata::sim {

struct LidarParams {
  bool noise = true;       ///< Add the laser's Gaussian range noise (LaserSpec noise_mean/stddev).
  std::uint64_t seed = 1;  ///< Noise stream; the same seed gives the same scan.
  bool parallel = true;    ///< Cast lines on all cores (TBB); the result does not depend on it.
};

/// Ranges of every line [m], line-major: ranges[line * samples + beam]; +inf for no return
/// within the laser's maximum range. Each line is cast from the laser pose that forward
/// kinematics gives for its joint command, with the robot at T_world_base.
std::vector<float> simulate_ranges(const RayCaster& world, const robot::RobotModel& model,
                                   const std::vector<robot::LineCommand>& lines,
                                   const Eigen::Isometry3d& T_world_base,
                                   const LidarParams& params = {});

/// A simulated 3D scan: the lines' returns within [min_range, max_range], assembled in the
/// robot's sensor frame (ScanAssembler); T_world_sensor = T_world_base * T_base_sensor.
data::Scan simulate_scan(const RayCaster& world, const robot::RobotModel& model,
                         const std::vector<robot::LineCommand>& lines,
                         const Eigen::Isometry3d& T_world_base, const LidarParams& params = {},
                         double stamp = 0.0);

}  // namespace strata::sim
