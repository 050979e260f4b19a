// strata's own scan log as a ScanSource: the index is sensor.yaml and the TUM files.

#include <limits>
#include <strata/data/pcd_io.hpp>
#include <strata/data/scan_source.hpp>

#include "indexed_source.hpp"
#include "scan_log_index.hpp"

namespace strata::data {

std::unique_ptr<ScanSource> open_scan_log(const std::string& dir) {
  const detail::ScanLogIndex index = detail::read_scan_log_index(dir);
  if (index.scan_count == 0) throw ParseError::in_file(dir, "the scan log holds no scans");
  // A missing scans/ folder is an error here; a single missing file is read()'s to report.
  const std::string scans_dir = (std::filesystem::path(dir) / "scans").string();
  if (detail::list_files(scans_dir, ".pcd").empty()) {
    throw ParseError::in_file(scans_dir, "no PCD files, but sensor.yaml lists " +
                                             std::to_string(index.scan_count) + " scans");
  }

  SourceInfo info;
  info.format = SourceFormat::scan_log;
  info.dir = dir;
  info.sensor.min_range = index.sensor.min_range;
  info.sensor.max_range = index.sensor.max_range > 0.0 ? index.sensor.max_range
                                                       : std::numeric_limits<double>::infinity();
  info.sensor.range_sigma = index.sensor.range_sigma;
  info.base_height = index.sensor.base_height;
  const std::string limits_error = validate(info.sensor);
  if (!limits_error.empty()) {
    throw ParseError::in_file((std::filesystem::path(dir) / "sensor.yaml").string(), limits_error);
  }

  std::vector<detail::IndexedScan> scans(index.scan_count);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    detail::IndexedScan& s = scans[i];
    s.path = detail::scan_log_scan_path(dir, i);
    s.stamp = index.odometry.poses[i].stamp;
    s.T_odom_base = index.odometry.poses[i].T_world_body();
    s.T_base_sensor = index.T_base_sensor(i);
    if (index.ground_truth) s.T_world_base_true = index.ground_truth->poses[i].T_world_body();
  }
  std::vector<detail::IndexedScan> lines;
  if (index.lines) {
    for (std::size_t k = 0; k < index.lines->poses.size(); ++k) {
      detail::IndexedScan l;
      l.path = detail::scan_log_line_path(dir, k);
      l.stamp = index.lines->poses[k].stamp;
      l.T_odom_base = index.lines->poses[k].T_world_body();
      l.T_base_sensor = index.T_base_sensor(0);
      lines.push_back(std::move(l));
    }
  }
  return std::make_unique<detail::IndexedSource>(
      std::move(info), std::move(scans),
      [](const std::string& path) { return read_pcd(path).points; }, std::move(lines));
}

}  // namespace strata::data
