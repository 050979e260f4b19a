#pragma once
/// @file A simulated world: the collision geometry of an SDFormat world as triangle meshes.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace strata::sim {

/// Triangles in the world frame [m]. Faces wind counter-clockwise seen from outside, so that
/// geometric normals point out of solids (a ray hitting a face from behind is inside).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< Vertex indices.

  /// Appends `other`, re-indexing its triangles.
  void append(const TriangleMesh& other);
};

/// One collision element of the world.
struct WorldObject {
  std::string name;  ///< "model::link::collision" (nested models joined by "::").
  TriangleMesh mesh;
};

struct World {
  std::string name;
  std::vector<WorldObject> objects;

  /// Bounding box of every vertex; empty box when there is no geometry.
  Eigen::AlignedBox3d bounds() const;
};

/// Loads the first world of an SDFormat file (SDF 1.6 or later): the collision geometry of every
/// model, nested models included, placed by the model, link and collision poses. Box, cylinder,
/// sphere, plane (its `<size>` gives the extent) and mesh (OBJ, STL and anything else assimp
/// reads; URIs relative to the file, or file://; `<scale>` applied).
/// @throws data::ParseError naming the file when sdformat reports errors, there is no world, a
/// geometry type is not supported (named with its element), or a mesh fails to load (named).
World load_world(const std::string& path);

}  // namespace strata::sim
