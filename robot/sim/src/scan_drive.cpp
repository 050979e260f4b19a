#include <cmath>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/sim/scan_drive.hpp>
#include <string>

namespace strata::sim {
namespace {

void scan_into(SimulatedRobot& robot, const data::TiltScanPattern& pattern, data::ScanLog& log) {
  robot::RobotScan s = robot.take_scan(pattern);
  data::add_scan(log, std::move(s.scan.points), s.scan.stamp, s.T_odom_base, s.T_base_sensor,
                 robot.true_pose_for_evaluation());
}

}  // namespace

std::string validate(const ScanDriveParams& p) {
  // Closer than a centimetre a drive of metres becomes hundreds of thousands of scans.
  if (!(p.scan_every >= 0.01) || !std::isfinite(p.scan_every)) {
    return "scan_every must be >= 0.01 m, got " + mapping::value_text(p.scan_every);
  }
  return {};
}

ScanDriveResult drive_and_scan(SimulatedRobot& robot, const std::vector<Eigen::Vector2d>& path,
                               const ScanDriveParams& p) {
  const std::string err = validate(p);
  if (!err.empty()) throw std::invalid_argument("drive_and_scan: " + err);
  ScanDriveResult r;
  const robot::LaserSpec& laser = robot.model().laser();
  r.log.sensor.robot = robot.model().name();
  r.log.sensor.range_sigma = laser.noise_stddev;
  r.log.sensor.min_range = laser.min_range;
  r.log.sensor.max_range = laser.max_range;
  r.log.sensor.base_height = -robot.model().ground_z();
  scan_into(robot, p.pattern, r.log);
  double since_scan = 0.0;
  for (const Eigen::Vector2d& goal : path) {
    // Drive towards the waypoint in pieces that end where the next scan is due.
    while (true) {
      const Eigen::Vector2d here = robot.odometry().translation().head<2>();
      const double left = (goal - here).norm();
      if (left <= 1e-6) break;
      const double piece = std::min(left, p.scan_every - since_scan);
      const Eigen::Vector2d target = here + (goal - here) * (piece / left);
      r.stop = robot.follow_segment(target);
      r.distance += r.stop.distance;
      since_scan += r.stop.distance;
      if (r.stop.reason != robot::StopReason::reached) {
        scan_into(robot, p.pattern, r.log);
        return r;
      }
      if (since_scan >= p.scan_every - 1e-6) {
        scan_into(robot, p.pattern, r.log);
        since_scan = 0.0;
      }
      if (piece >= left) break;
    }
    ++r.waypoints_reached;
  }
  if (since_scan > 1e-6) scan_into(robot, p.pattern, r.log);
  return r;
}

}  // namespace strata::sim
