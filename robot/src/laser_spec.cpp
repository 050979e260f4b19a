#include <stdexcept>
#include <strata/robot/laser_spec.hpp>

namespace strata::robot {

std::string validate(const LaserSpec& s) {
  if (s.samples < 1) return "laser samples must be >= 1, got " + std::to_string(s.samples);
  if (!std::isfinite(s.min_angle) || !std::isfinite(s.max_angle) || s.max_angle < s.min_angle) {
    return "laser angles must be finite with min_angle <= max_angle, got " +
           std::to_string(s.min_angle) + " .. " + std::to_string(s.max_angle);
  }
  if (s.max_angle - s.min_angle > 2.0 * M_PI + 1e-9) return "laser field of view exceeds 2 pi";
  if (!(s.min_range >= 0.0) || !(s.max_range > s.min_range) || !std::isfinite(s.max_range)) {
    return "laser range must satisfy 0 <= min < max < inf, got " + std::to_string(s.min_range) +
           " .. " + std::to_string(s.max_range);
  }
  if (!(s.noise_stddev >= 0.0) || !std::isfinite(s.noise_stddev)) {
    return "laser noise stddev must be >= 0, got " + std::to_string(s.noise_stddev);
  }
  if (!std::isfinite(s.noise_mean)) return "laser noise mean must be finite";
  if (!(s.update_rate > 0.0)) {
    return "laser update_rate must be > 0, got " + std::to_string(s.update_rate);
  }
  return {};
}

std::vector<Eigen::Vector3f> beam_directions(const LaserSpec& s) {
  const std::string err = validate(s);
  if (!err.empty()) throw std::invalid_argument("beam_directions: " + err);
  std::vector<Eigen::Vector3f> dirs;
  dirs.reserve(static_cast<std::size_t>(s.samples));
  const double step = s.samples > 1 ? (s.max_angle - s.min_angle) / (s.samples - 1) : 0.0;
  for (int i = 0; i < s.samples; ++i) {
    const double a = s.min_angle + i * step;
    dirs.emplace_back(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f);
  }
  return dirs;
}

}  // namespace strata::robot
