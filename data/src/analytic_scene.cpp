#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <strata/data/analytic_scene.hpp>

namespace strata::data {

std::optional<double> AnalyticScene::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                          double max_range) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes) {
    // Slab test: the ray is inside the box for t in [t_near, t_far].
    double t_near = 0.0, t_far = max_range;
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      if (std::abs(dir[a]) < 1e-15) {
        miss = origin[a] < b.min[a] || origin[a] > b.max[a];
        continue;
      }
      double t0 = (b.min[a] - origin[a]) / dir[a];
      double t1 = (b.max[a] - origin[a]) / dir[a];
      if (t0 > t1) std::swap(t0, t1);
      t_near = std::max(t_near, t0);
      t_far = std::min(t_far, t1);
      miss = t_near > t_far;
    }
    if (!miss) best = std::min(best, t_near);
  }
  if (best > max_range) return std::nullopt;
  return best;
}

Scan simulate_scan(const AnalyticScene& scene, const Eigen::Isometry3d& T_world_sensor,
                   const std::vector<Eigen::Vector3f>& directions, double max_range,
                   double range_sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Scan scan;
  scan.T_world_sensor = T_world_sensor;
  scan.points.reserve(directions.size());
  const Eigen::Vector3d origin = T_world_sensor.translation();
  for (const Eigen::Vector3f& d : directions) {
    const Eigen::Vector3d dir_world = T_world_sensor.linear() * d.cast<double>();
    const std::optional<double> range = scene.cast(origin, dir_world, max_range);
    const double n = range_sigma > 0.0 ? range_sigma * noise(rng) : 0.0;
    if (!range) continue;
    scan.points.push_back((d.cast<double>() * (*range + n)).cast<float>());
  }
  return scan;
}

AnalyticScene demo_room_scene() {
  AnalyticScene s;
  auto box = [&](double x0, double y0, double z0, double x1, double y1, double z1) {
    s.boxes.push_back({Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)});
  };
  box(-6, -4, -0.2, 6, 4, 0.0);  // floor, top at z = 0
  box(-6.2, -4, 0, -6, 4, 2.5);  // walls
  box(6, -4, 0, 6.2, 4, 2.5);
  box(-6, -4.2, 0, 6, -4, 2.5);
  box(-6, 4, 0, 6, 4.2, 2.5);
  box(-6.2, -4.2, 2.5, 6.2, 4.2, 2.7);  // ceiling
  box(2.0, 1.0, 0.72, 3.2, 1.8, 0.75);  // table top on four legs
  box(2.0, 1.0, 0, 2.05, 1.05, 0.72);
  box(3.15, 1.0, 0, 3.2, 1.05, 0.72);
  box(2.0, 1.75, 0, 2.05, 1.8, 0.72);
  box(3.15, 1.75, 0, 3.2, 1.8, 0.72);
  box(-4.0, -4.0, 1.2, -2.0, 0.0, 1.3);  // gallery deck over a passage, on a pier
  box(-4.0, -0.1, 0, -3.8, 0.0, 1.2);
  box(-1.0, 2.5, 0, 1.0, 4.0, 0.15);  // a step
  box(1.5, -2.5, 0, 1.8, -2.2, 2.5);  // a pillar
  return s;
}

}  // namespace strata::data
