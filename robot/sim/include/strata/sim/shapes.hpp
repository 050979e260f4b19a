#pragma once
/// @file Triangle meshes of the primitive shapes, placed by a pose (SDFormat conventions).

#include <Eigen/Geometry>
#include <strata/sim/world.hpp>

namespace strata::sim {

/// Box of `size` (x, y, z extents) centred at the origin of T_world_shape [m].
TriangleMesh box_mesh(const Eigen::Vector3d& size, const Eigen::Isometry3d& T_world_shape);

/// Closed cylinder about the z axis of T_world_shape, centred at its origin.
/// @param segments facets around the axis (>= 3).
TriangleMesh cylinder_mesh(double radius, double length, const Eigen::Isometry3d& T_world_shape,
                           int segments = 32);

/// Sphere centred at the origin of T_world_shape (a UV sphere of `rings` x 2 `rings` facets).
TriangleMesh sphere_mesh(double radius, const Eigen::Isometry3d& T_world_shape, int rings = 12);

/// One-sided rectangle of `size_x` x `size_y` through the origin of T_world_shape, facing
/// `normal` (in the shape frame).
TriangleMesh plane_mesh(const Eigen::Vector3d& normal, double size_x, double size_y,
                        const Eigen::Isometry3d& T_world_shape);

}  // namespace strata::sim
