// The ground under the robot that the loop enters into its scans (LoopParams::stand_radius).
#include <algorithm>
#include <cmath>
#include <strata/exploration/explorer.hpp>

namespace strata::exploration {
namespace {

// Points of the level ground under the base where `inside` holds (base frame, x and y [m])
// within `reach` [m] of the base, in the sensor frame (the frame of a scan's points): a grid of
// half the cell side `res`, so that every cell covered gets points wherever the grid of the map
// lies under the robot.
template <class Inside>
std::vector<Eigen::Vector3f> ground_points(const robot::RobotModel& model, double reach, double res,
                                           const Inside& inside) {
  const Eigen::Isometry3d T_sensor_base = model.T_base_sensor().inverse();
  std::vector<Eigen::Vector3f> out;
  const double step = 0.5 * res;
  const int n = static_cast<int>(std::ceil(reach / step));
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector3d p_base((i + 0.25) * step, (j + 0.25) * step, model.ground_z());
      if (inside(p_base.x(), p_base.y())) out.push_back((T_sensor_base * p_base).cast<float>());
    }
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3f> ground_disc(const robot::RobotModel& model, double radius,
                                         double res) {
  return ground_points(model, radius, res,
                       [&](double x, double y) { return std::hypot(x, y) <= radius; });
}

std::vector<Eigen::Vector3f> ground_under_footprint(const robot::RobotModel& model,
                                                    const planning::Footprint& footprint,
                                                    double res) {
  const double hl = 0.5 * footprint.length, hw = 0.5 * footprint.width;
  return ground_points(model, std::max(hl, hw), res,
                       [&](double x, double y) { return std::abs(x) <= hl && std::abs(y) <= hw; });
}

double turning_reach(const planning::Footprint& footprint, double res) {
  return 0.5 * std::hypot(footprint.length, footprint.width) + res;
}

std::vector<Eigen::Vector3f> ground_around_footprint(const robot::RobotModel& model,
                                                     const planning::Footprint& footprint,
                                                     double res) {
  const double hl = 0.5 * footprint.length, hw = 0.5 * footprint.width;
  const double radius = turning_reach(footprint, res);
  return ground_points(model, radius, res, [&](double x, double y) {
    return std::hypot(x, y) <= radius && (std::abs(x) > hl || std::abs(y) > hw);
  });
}

std::vector<Eigen::Vector3f> over_mapped_ground(const mapping::MlsMap& map,
                                                const Eigen::Isometry3d& T_map_sensor,
                                                const std::vector<Eigen::Vector3f>& points,
                                                double max_dz) {
  std::vector<Eigen::Vector3f> out;
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d q = T_map_sensor * p.cast<double>();
    for (const mapping::Patch& patch : map.patches(map.cell_at(q.x(), q.y()))) {
      if (std::abs(static_cast<double>(patch.mean) - q.z()) <= max_dz) {
        out.push_back(p);
        break;
      }
    }
  }
  return out;
}

}  // namespace strata::exploration
