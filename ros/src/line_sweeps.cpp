#include <algorithm>
#include <cmath>
#include <strata/ros/line_sweeps.hpp>
#include <utility>

namespace strata::ros {
namespace {

// Tilt changes smaller than this are a laser holding still (or noise in a recorded tf) [rad].
constexpr double kTiltEpsilon = 1e-4;

double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

}  // namespace

LineOrientation line_orientation(const Eigen::Matrix3d& R_base_laser, double stamp) {
  const Eigen::Vector3d x = R_base_laser.col(0);
  LineOrientation o;
  o.stamp = stamp;
  o.pan = std::atan2(x.y(), x.x());
  o.tilt = -std::asin(std::clamp(x.z(), -1.0, 1.0));
  return o;
}

std::vector<std::size_t> scan_starts(const std::vector<LineOrientation>& lines, double max_line_gap,
                                     double pan_tolerance) {
  std::vector<std::size_t> starts;
  std::vector<std::pair<double, int>> swept;  // (pan, direction) of the current scan's sweeps
  std::size_t sweep_start = 0;
  double sweep_pan = 0.0;
  int direction = 0;  // of the current sweep: +1, -1, or 0 until its tilt first changes
  const auto begin_scan = [&](std::size_t k) {
    starts.push_back(k);
    swept.clear();
    sweep_start = k;
    sweep_pan = lines[k].pan;
    direction = 0;
  };
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (k == 0 || lines[k].stamp - lines[k - 1].stamp > max_line_gap) {
      begin_scan(k);
      continue;
    }
    const double d = lines[k].tilt - lines[k - 1].tilt;
    if (std::abs(d) <= kTiltEpsilon) continue;
    const int s = d > 0 ? 1 : -1;
    if (direction != 0 && s != direction) {  // a new sweep begins at this line
      sweep_start = k;
      sweep_pan = lines[k].pan;
      direction = 0;
      continue;  // its direction is that of its next tilt change
    }
    if (direction != 0) continue;
    direction = s;
    const bool again = std::any_of(swept.begin(), swept.end(), [&](const auto& p) {
      return p.second == s && angle_between(p.first, sweep_pan) <= pan_tolerance;
    });
    if (again) {
      const double pan = sweep_pan;
      const std::size_t at = sweep_start;
      if (at != starts.back()) begin_scan(at);
      sweep_pan = pan;
      direction = s;
    }
    swept.emplace_back(sweep_pan, s);
  }
  return starts;
}

}  // namespace strata::ros
