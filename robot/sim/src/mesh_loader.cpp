#include "mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <strata/data/parse_error.hpp>

namespace strata::sim::detail {

TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale,
                            const Eigen::Isometry3d& T_world_mesh) {
  Assimp::Importer importer;
  // Node transforms are baked in so that every mesh comes out in the file's own frame.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) {
    throw data::ParseError::in_file(
        path, std::string("mesh failed to load: ") + importer.GetErrorString());
  }
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d local(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
      out.vertices.push_back((T_world_mesh * local).cast<float>());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                 base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  if (out.triangles.empty()) throw data::ParseError::in_file(path, "mesh has no triangles");
  return out;
}

}  // namespace strata::sim::detail
