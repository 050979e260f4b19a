#include <cmath>
#include <optional>
#include <stdexcept>
#include <strata/robot/scan_pattern.hpp>

namespace strata::robot {
namespace {

// `angle` moved by a multiple of 2 pi into [lower, upper], or nullopt when no turn fits.
std::optional<double> wrap_into(double angle, double lower, double upper) {
  if (std::isinf(lower) || std::isinf(upper)) return angle;
  constexpr double kEps = 1e-9;
  const double k = std::ceil((lower - kEps - angle) / (2.0 * M_PI));
  const double a = angle + k * 2.0 * M_PI;
  if (a <= upper + kEps) return a;
  return std::nullopt;
}

double pan_angle(const data::TiltScanPattern& p, int i) { return 2.0 * M_PI * i / p.pan_count; }

}  // namespace

data::TiltScanPattern scan_pattern_for(const LaserSpec& laser, data::TiltScanPattern pattern) {
  pattern.beams = laser.samples;
  pattern.field_of_view = laser.max_angle - laser.min_angle;
  pattern.max_range = laser.max_range;
  return pattern;
}

std::string validate(const data::TiltScanPattern& p, const RobotModel& model) {
  if (p.pan_count < 1)
    return "scan pattern pan_count must be >= 1, got " + std::to_string(p.pan_count);
  if (!(p.tilt_step > 0.0)) return "scan pattern tilt_step must be > 0";
  if (!(p.tilt_max >= p.tilt_min)) return "scan pattern tilt_max must be >= tilt_min";
  const Joint& tilt = model.tilt_joint();
  constexpr double kEps = 1e-9;
  if (p.tilt_min < tilt.lower - kEps || p.tilt_max > tilt.upper + kEps) {
    return "tilt sweep " + std::to_string(p.tilt_min) + " .. " + std::to_string(p.tilt_max) +
           " rad exceeds joint '" + tilt.name + "' limits " + std::to_string(tilt.lower) + " .. " +
           std::to_string(tilt.upper) + " rad";
  }
  const Joint& pan = model.pan_joint();
  for (int i = 0; i < p.pan_count; ++i) {
    if (!wrap_into(pan_angle(p, i), pan.lower, pan.upper)) {
      return "pan angle " + std::to_string(pan_angle(p, i)) + " rad is outside joint '" + pan.name +
             "' limits " + std::to_string(pan.lower) + " .. " + std::to_string(pan.upper) + " rad";
    }
  }
  return {};
}

std::vector<LineCommand> scan_lines(const data::TiltScanPattern& p, const RobotModel& model) {
  const std::string err = validate(p, model);
  if (!err.empty()) throw std::invalid_argument("scan_lines: " + err);
  const int tilts = data::tilt_steps(p);
  std::vector<LineCommand> lines;
  lines.reserve(static_cast<std::size_t>(p.pan_count * tilts));
  for (int i = 0; i < p.pan_count; ++i) {
    const double pan =
        *wrap_into(pan_angle(p, i), model.pan_joint().lower, model.pan_joint().upper);
    for (int t = 0; t < tilts; ++t) lines.push_back({pan, p.tilt_min + t * p.tilt_step});
  }
  return lines;
}

}  // namespace strata::robot
