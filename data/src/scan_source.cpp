#include <cmath>
#include <stdexcept>
#include <strata/data/scan_source.hpp>

namespace strata::data {

SourceScan ScanSource::read_line(std::size_t k) const {
  throw std::out_of_range("ScanSource::read_line: line " + std::to_string(k) +
                          " of a source without lines");
}

const char* to_string(SourceFormat format) {
  switch (format) {
    case SourceFormat::scan_log:
      return "scan_log";
    case SourceFormat::threedtk:
      return "3dtk";
    case SourceFormat::kitti:
      return "kitti";
    case SourceFormat::pcd_folder:
      return "pcd_folder";
    case SourceFormat::rosbag:
      return "rosbag";
  }
  return "unknown";
}

std::string validate(const SensorLimits& limits) {
  if (!(limits.min_range >= 0.0) || std::isinf(limits.min_range)) {
    return "min_range must be finite and >= 0, got " + std::to_string(limits.min_range);
  }
  if (!(limits.max_range > limits.min_range)) {
    return "max_range must exceed min_range (" + std::to_string(limits.min_range) + "), got " +
           std::to_string(limits.max_range);
  }
  if (limits.range_sigma && !(*limits.range_sigma >= 0.0 && std::isfinite(*limits.range_sigma))) {
    return "range_sigma must be finite and >= 0, got " + std::to_string(*limits.range_sigma);
  }
  return "";
}

std::string validate(const PcdFolderSourceOptions& options) {
  if (options.T_base_sensor) {
    const Eigen::Isometry3d& T = *options.T_base_sensor;
    if (!T.matrix().allFinite()) return "T_base_sensor is not finite";
    if (!(T.linear() * T.linear().transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6) ||
        T.linear().determinant() < 0.0) {
      return "T_base_sensor rotation is not a rotation";
    }
  }
  return validate(options.sensor);
}

std::unique_ptr<ScanSource> open_scan_source(const std::string& dir,
                                             const ScanSourceOptions& options) {
  const bool wants_trajectory = options.format == SourceFormat::pcd_folder;
  if (wants_trajectory && options.trajectory.empty()) {
    throw std::invalid_argument("open_scan_source: a PCD folder needs a TUM trajectory");
  }
  if (!wants_trajectory && !options.trajectory.empty()) {
    throw std::invalid_argument(std::string("open_scan_source: a trajectory goes with a PCD "
                                            "folder only, not with format ") +
                                to_string(options.format));
  }
  switch (options.format) {
    case SourceFormat::scan_log:
      return open_scan_log(dir);
    case SourceFormat::threedtk:
      return open_3dtk_folder(dir, options.threedtk);
    case SourceFormat::kitti:
      return open_kitti_folder(dir, options.kitti);
    case SourceFormat::pcd_folder:
      return open_pcd_folder(dir, options.trajectory, options.pcd);
    case SourceFormat::rosbag:
      throw std::invalid_argument(
          "open_scan_source: a ROS bag is opened by strata::ros "
          "(ros::open_rosbag), not by the data module");
  }
  throw std::invalid_argument("open_scan_source: unknown format");
}

}  // namespace strata::data
