#pragma once
// Reading mesh files (OBJ, STL, and whatever else assimp reads) into triangles.

#include <Eigen/Geometry>
#include <strata/sim/world.hpp>
#include <string>

namespace strata::sim::detail {

/// All meshes of the file, vertices scaled per axis by `scale` and then placed by T_world_mesh.
/// @throws data::ParseError naming the file when assimp cannot read it or it has no triangles.
TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale,
                            const Eigen::Isometry3d& T_world_mesh);

}  // namespace strata::sim::detail
