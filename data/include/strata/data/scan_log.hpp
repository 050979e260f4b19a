#pragma once
/// @file Scan logs (DESIGN.md section 8): a folder of PCD scans with odometry, optional ground
/// truth and the sensor description.
///
/// Layout: `scans/NNNNNN.pcd` (binary x y z, points in the sensor frame at scan time, six-digit
/// index from 000000), `odometry.tum` (T_odom_base at each scan, one line per scan, in scan
/// order), optional `ground_truth.tum` (T_world_base, same stamps), and `sensor.yaml`:
///
///     format: strata_scan_log
///     version: 1
///     robot: pioneer2at          # informative
///     scan_count: 12
///     range_sigma: 0.01          # [m]
///     min_range: 0.1             # [m]
///     max_range: 30              # [m]
///     T_base_sensor: [r00, r01, r02, tx, r10, r11, r12, ty, r20, r21, r22, tz]
///     base_height: 0.11          # [m], optional (logs before it lack it)
///
/// or `T_base_sensor_per_scan: [[12 numbers], ...]` when the sensor mount changes between scans.
/// Optional `lines/NNNNNN.pcd` with `lines.tum`: the laser lines the robot localized from between
/// its 3D scans (MappingPipeline::localize), never inserted, mounted by the first scan's
/// T_base_sensor; a replay localizes from them where the run did.
/// Every number is written with 17 significant digits, so a round trip is exact.

#include <Eigen/Geometry>
#include <optional>
#include <strata/data/scan.hpp>
#include <strata/data/trajectory.hpp>
#include <string>
#include <vector>

namespace strata::data {

struct ScanLogSensor {
  /// One transform for all scans, or one per scan.
  std::vector<Eigen::Isometry3d> T_base_sensor{Eigen::Isometry3d::Identity()};
  double range_sigma = 0.0;  ///< Range noise standard deviation [m].
  double min_range = 0.0;    ///< [m]
  double max_range = 0.0;    ///< [m]; 0 when unknown.
  std::string robot;         ///< Robot name, informative.
  /// Height of the base frame's origin above the ground contact [m] (a Pioneer 2-AT's is 0.11):
  /// what MCL needs to stand the robot on the mapped terrain. nullopt when the log does not say
  /// (logs written before the key existed, robots that are not ground robots).
  std::optional<double> base_height;
};

/// A laser line taken between 3D scans to localize from (not inserted into the map).
struct LogLine {
  std::vector<Eigen::Vector3f> points;  ///< Sensor frame [m].
  double stamp = 0.0;                   ///< [s]
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
};

/// A scan log in memory. scans[i] goes with odometry.poses[i] (and ground_truth->poses[i]);
/// scans[i].stamp equals the pose stamp and scans[i].T_world_sensor is
/// odometry.poses[i].T_world_body() * T_base_sensor(i), which add_scan and read_scan_log keep.
struct ScanLog {
  std::vector<Scan> scans;
  Trajectory odometry;
  std::optional<Trajectory> ground_truth;
  ScanLogSensor sensor;
  std::vector<LogLine> lines;  ///< In time order, between (and among) the scans.

  /// T_base_sensor of scan `i` (the fixed one when there is only one).
  const Eigen::Isometry3d& T_base_sensor(std::size_t i) const {
    return sensor.T_base_sensor.size() == 1 ? sensor.T_base_sensor.front()
                                            : sensor.T_base_sensor.at(i);
  }
};

/// Appends a scan taken at odometry pose T_odom_base (and, for simulated logs, the true
/// T_world_base) with the sensor at T_base_sensor. The first scan sets a fixed T_base_sensor;
/// a later different one switches the log to one transform per scan.
void add_scan(ScanLog& log, std::vector<Eigen::Vector3f> points_sensor, double stamp,
              const Eigen::Isometry3d& T_odom_base, const Eigen::Isometry3d& T_base_sensor,
              const std::optional<Eigen::Isometry3d>& T_world_base_true = std::nullopt);

/// Appends a localization line taken at odometry pose T_odom_base.
void add_line(ScanLog& log, std::vector<Eigen::Vector3f> points_sensor, double stamp,
              const Eigen::Isometry3d& T_odom_base);

/// Writes the log into folder `dir` (created when missing; existing scans/ files are replaced),
/// every file atomically.
/// @throws std::invalid_argument when the counts of scans, poses and transforms disagree;
/// std::runtime_error when a file cannot be written.
void write_scan_log(const std::string& dir, const ScanLog& log);

/// Reads a log folder.
/// @throws ParseError naming the file on a malformed sensor.yaml, PCD or TUM file, or when the
/// number of scans, odometry poses, ground-truth poses and scan_count disagree.
ScanLog read_scan_log(const std::string& dir);

}  // namespace strata::data
