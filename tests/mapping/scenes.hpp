#pragma once
// Analytic point sets for the mapping tests: every figure they produce is known exactly.

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <strata/data/scan.hpp>
#include <vector>

namespace strata::mapping::test {

/// A scan whose points are given in the world frame; the sensor stands at `origin`.
inline data::Scan scan_from_world(const std::vector<Eigen::Vector3f>& world,
                                  const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  data::Scan s;
  s.T_world_sensor = Eigen::Isometry3d::Identity();
  s.T_world_sensor.translation() = origin;
  for (const auto& p : world) s.points.push_back(p - origin.cast<float>());
  return s;
}

/// Points z = height(x, y) on a grid of `step` over [x0, x1) x [y0, y1).
inline std::vector<Eigen::Vector3f> surface(float x0, float x1, float y0, float y1, float step,
                                            const std::function<float(float, float)>& height) {
  // Integer counts: accumulating `x += step` in float drifts and adds a stray row.
  std::vector<Eigen::Vector3f> pts;
  const int nx = static_cast<int>(std::lround((x1 - x0) / step));
  const int ny = static_cast<int>(std::lround((y1 - y0) / step));
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const float x = x0 + (static_cast<float>(i) + 0.5f) * step;
      const float y = y0 + (static_cast<float>(j) + 0.5f) * step;
      pts.emplace_back(x, y, height(x, y));
    }
  }
  return pts;
}

inline std::vector<Eigen::Vector3f> flat(float x0, float x1, float y0, float y1, float z,
                                         float step = 0.025f) {
  return surface(x0, x1, y0, y1, step, [z](float, float) { return z; });
}

/// A wall in the plane x = `x`, from y0 to y1 and z0 to z1.
inline std::vector<Eigen::Vector3f> wall_x(float x, float y0, float y1, float z0, float z1,
                                           float step = 0.02f) {
  std::vector<Eigen::Vector3f> pts;
  const int ny = static_cast<int>(std::lround((y1 - y0) / step));
  const int nz = static_cast<int>(std::lround((z1 - z0) / step));
  for (int j = 0; j < ny; ++j) {
    for (int k = 0; k <= nz; ++k) {
      pts.emplace_back(x, y0 + (static_cast<float>(j) + 0.5f) * step,
                       z0 + (z1 - z0) * static_cast<float>(k) / static_cast<float>(nz));
    }
  }
  return pts;
}

inline void append(std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b) {
  a.insert(a.end(), b.begin(), b.end());
}

}  // namespace strata::mapping::test
