#pragma once
/// @file The pose of a ground robot standing on the MLS surface.

#include <Eigen/Geometry>
#include <optional>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>

namespace strata::estimation {

/// T_world_base of a robot at (x, y) heading `yaw` on the patch whose top is closest to `z_hint`
/// (within the map's max_neighbour_dz): z is the patch top, roll and pitch those of the
/// least-squares plane through the patch and its neighbours (DESIGN.md section 7: height, roll
/// and pitch follow the terrain). The base's x axis is the heading projected onto that plane.
/// nullopt when there is no such patch.
std::optional<Eigen::Isometry3d> pose_on_terrain(const mapping::MlsMap& map, double x, double y,
                                                 double yaw, double z_hint);

/// The patch of the cell at (x, y) whose top is closest to z, within max_neighbour_dz.
std::optional<mapping::PatchRef> level_at(const mapping::MlsMap& map, double x, double y, double z);

}  // namespace strata::estimation
