#include <cmath>
#include <stdexcept>
#include <strata/data/scan_source.hpp>

namespace strata::data {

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

}  // namespace strata::data
