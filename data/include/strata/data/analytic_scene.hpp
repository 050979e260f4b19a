#pragma once
/// @file A scene of axis-aligned boxes with exact ray casting: known truth for tests, the demo and
/// benchmarks, where no simulator or recorded data is needed.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <strata/data/scan.hpp>
#include <vector>

namespace strata::data {

struct Box {
  Eigen::Vector3d min;  ///< [m]
  Eigen::Vector3d max;  ///< [m]
};

struct AnalyticScene {
  std::vector<Box> boxes;

  /// Distance along the unit direction `dir` from `origin` to the first box surface within
  /// `max_range`, or nullopt. A ray starting inside a box hits at distance 0.
  std::optional<double> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                             double max_range) const;
};

/// Scans `scene` from `T_world_sensor` along `directions` (sensor frame, unit). Each hit becomes a
/// point in the sensor frame, its range perturbed by Gaussian noise of `range_sigma` [m] drawn
/// from `seed`. Rays without a hit give no point.
Scan simulate_scan(const AnalyticScene& scene, const Eigen::Isometry3d& T_world_sensor,
                   const std::vector<Eigen::Vector3f>& directions, double max_range,
                   double range_sigma = 0.0, std::uint64_t seed = 1);

/// A furnished room for demos and benchmarks: 12 x 8 m floor, 2.5 m walls, a table the robot can
/// see under, a bridge-like gallery, a step and a pillar. The sensor stands near the centre.
AnalyticScene demo_room_scene();

}  // namespace strata::data
