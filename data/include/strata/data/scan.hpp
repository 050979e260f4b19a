#pragma once
/// @file One 3D laser scan: points in the sensor frame plus the pose they were taken at.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace strata::data {

/// A 3D scan. Points are in the sensor frame [m]; `T_world_sensor` maps them into the world
/// (map) frame. Right-handed, x forward, y left, z up (REP 103), whatever the source format.
struct Scan {
  std::vector<Eigen::Vector3f> points;  ///< Sensor frame [m].
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();
  double stamp = 0.0;  ///< [s]
};

}  // namespace strata::data
