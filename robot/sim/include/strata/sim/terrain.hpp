#pragma once
/// @file A wheeled base resting on the terrain under its ground contacts.

#include <Eigen/Geometry>
#include <optional>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ray_caster.hpp>
#include <string>
#include <vector>

namespace strata::sim {

/// The base pose on the terrain and the ground heights it rests on.
struct TerrainPose {
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  std::vector<double> contact_heights;  ///< World z under each ground contact [m].
  double slope = 0.0;                   ///< Angle of the fitted ground plane to horizontal [rad].
};

/// Outcome of looking for ground under the contacts.
struct TerrainQuery {
  std::optional<TerrainPose> pose;  ///< Set when every contact found ground.
  std::string problem;              ///< Otherwise: which contact, where, and why.
  bool inside_geometry = false;     ///< A contact ray started inside a solid.
};

/// Rests the robot at (x, y) with heading `yaw` [rad]: casts down at each ground contact
/// (RobotModel::ground_contacts, rotated by yaw) from `z_from[i]` (world z [m]) over `depth`
/// [m], fits the plane z = a + b u + c v through the heights (u, v: contact position in the
/// heading frame) by least squares, and stands the base on it (height, roll, pitch).
TerrainQuery rest_on_terrain(const RayCaster& world, const robot::RobotModel& model, double x,
                             double y, double yaw, const std::vector<double>& z_from, double depth);

/// Heading of T_world_base: the angle of its x axis projected on the ground plane [rad].
double yaw_of(const Eigen::Isometry3d& T_world_base);

}  // namespace strata::sim
