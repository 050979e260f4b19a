#pragma once
// Internal: the part of a scan log that is not scans (sensor.yaml and the trajectories), shared by
// read_scan_log (which then reads every scan) and open_scan_log (which reads them one at a time).

#include <cstddef>
#include <optional>
#include <strata/data/scan_log.hpp>
#include <string>

namespace strata::data::detail {

struct ScanLogIndex {
  ScanLogSensor sensor;
  std::size_t scan_count = 0;  ///< sensor.yaml's scan_count; the trajectories have as many poses.
  Trajectory odometry;
  std::optional<Trajectory> ground_truth;
  std::optional<Trajectory> lines;  ///< lines.tum, where the log has localization lines.

  const Eigen::Isometry3d& T_base_sensor(std::size_t i) const {
    return sensor.T_base_sensor.size() == 1 ? sensor.T_base_sensor.front()
                                            : sensor.T_base_sensor.at(i);
  }
};

/// Reads and cross-checks sensor.yaml, odometry.tum and ground_truth.tum of the log in `dir`;
/// reads no scan. @throws ParseError naming the file (and line) that is wrong.
ScanLogIndex read_scan_log_index(const std::string& dir);

/// Path of scan `i`: `<dir>/scans/NNNNNN.pcd`.
std::string scan_log_scan_path(const std::string& dir, std::size_t i);
/// Path of localization line `k`: `<dir>/lines/NNNNNN.pcd`.
std::string scan_log_line_path(const std::string& dir, std::size_t k);

}  // namespace strata::data::detail
