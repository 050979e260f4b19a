#pragma once
/// @file Driving a simulated robot along a path, scanning at regular distances, into a scan log.

#include <Eigen/Core>
#include <strata/data/scan_log.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <string>
#include <vector>

namespace strata::sim {

struct ScanDriveParams {
  double scan_every = 2.0;  ///< Distance driven between scans (>= 0.01 m); also at start and end.
  data::TiltScanPattern pattern;  ///< Pan angles and tilt sweep of each scan.
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const ScanDriveParams& params);

struct ScanDriveResult {
  data::ScanLog log;                  ///< Scans with odometry and (evaluation) ground truth.
  robot::FollowResult stop;           ///< How the last segment ended.
  std::size_t waypoints_reached = 0;  ///< Of the path.
  double distance = 0.0;              ///< Driven in total, by odometry [m].
};

/// Scans, then drives through `path_odom` (x, y waypoints in the odometry frame), scanning after
/// every `scan_every` metres and at the end; stops at the first segment that ends in a fall, a
/// collision or too steep ground (after one last scan there). The log's ground truth comes from
/// the robot's evaluation accessor; its base_height is the model's (-RobotModel::ground_z()).
/// @throws std::invalid_argument when the params are invalid or the pattern does not fit.
ScanDriveResult drive_and_scan(SimulatedRobot& robot, const std::vector<Eigen::Vector2d>& path_odom,
                               const ScanDriveParams& params = {});

}  // namespace strata::sim
