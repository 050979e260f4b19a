#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <strata/data/tilt_scan_pattern.hpp>
#include <string>

namespace strata::data {

int tilt_steps(const TiltScanPattern& p) {
  // The small epsilon keeps the last step when (max - min) / step is an integer in exact
  // arithmetic but falls just short of it in floating point.
  return static_cast<int>(std::floor((p.tilt_max - p.tilt_min) / p.tilt_step + 1e-9)) + 1;
}

std::vector<Eigen::Vector3f> tilt_scan_directions(const TiltScanPattern& p) {
  if (p.pan_count < 1 || p.beams < 1 || !(p.tilt_step > 0.0) || !(p.tilt_max >= p.tilt_min) ||
      !(p.field_of_view >= 0.0)) {
    throw std::invalid_argument("tilt_scan_directions: invalid pattern (pan_count " +
                                std::to_string(p.pan_count) + ", beams " + std::to_string(p.beams) +
                                ", tilt_step " + std::to_string(p.tilt_step) + ")");
  }
  const int tilts = tilt_steps(p);
  std::vector<Eigen::Vector3f> dirs;
  dirs.reserve(static_cast<std::size_t>(p.pan_count) * static_cast<std::size_t>(tilts) *
               static_cast<std::size_t>(p.beams));
  const double beam_step = p.beams > 1 ? p.field_of_view / (p.beams - 1) : 0.0;
  for (int pan = 0; pan < p.pan_count; ++pan) {
    const Eigen::AngleAxisd R_pan(2.0 * M_PI * pan / p.pan_count, Eigen::Vector3d::UnitZ());
    for (int t = 0; t < tilts; ++t) {
      const Eigen::AngleAxisd R_tilt(p.tilt_min + t * p.tilt_step, Eigen::Vector3d::UnitY());
      const Eigen::Matrix3d R = (R_pan * R_tilt).toRotationMatrix();
      for (int b = 0; b < p.beams; ++b) {
        const double a = -0.5 * p.field_of_view + b * beam_step;
        dirs.push_back((R * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)).cast<float>());
      }
    }
  }
  return dirs;
}

}  // namespace strata::data
