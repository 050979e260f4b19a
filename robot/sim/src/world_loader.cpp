// SDFormat worlds through libsdformat: the collision elements of every model become meshes.

#include <console_bridge/console.h>

#include <filesystem>
#include <sdf/Box.hh>
#include <sdf/Collision.hh>
#include <sdf/Console.hh>
#include <sdf/Cylinder.hh>
#include <sdf/Geometry.hh>
#include <sdf/Link.hh>
#include <sdf/Mesh.hh>
#include <sdf/Model.hh>
#include <sdf/Plane.hh>
#include <sdf/Root.hh>
#include <sdf/Sphere.hh>
#include <sdf/World.hh>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/xml_depth.hpp>
#include <strata/mapping/map_range.hpp>
#include <strata/sim/shapes.hpp>
#include <strata/sim/world.hpp>
#include <string>

#include "mesh_loader.hpp"

namespace strata::sim {
namespace {

Eigen::Isometry3d to_isometry(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  T.linear() = Eigen::Quaterniond(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z())
                   .normalized()
                   .toRotationMatrix();
  return T;
}

// The pose of an element in its parent's frame, honouring `relative_to` where sdformat can.
template <typename Element>
Eigen::Isometry3d pose_in_parent(const Element& e) {
  ignition::math::Pose3d pose;
  if (e.SemanticPose().Resolve(pose).empty()) return to_isometry(pose);
  return to_isometry(e.RawPose());
}

const char* type_name(sdf::GeometryType t) {
  switch (t) {
    case sdf::GeometryType::EMPTY:
      return "empty";
    case sdf::GeometryType::BOX:
      return "box";
    case sdf::GeometryType::CYLINDER:
      return "cylinder";
    case sdf::GeometryType::PLANE:
      return "plane";
    case sdf::GeometryType::SPHERE:
      return "sphere";
    case sdf::GeometryType::MESH:
      return "mesh";
    case sdf::GeometryType::HEIGHTMAP:
      return "heightmap";
    case sdf::GeometryType::CAPSULE:
      return "capsule";
    case sdf::GeometryType::ELLIPSOID:
      return "ellipsoid";
  }
  return "unknown";
}

std::string resolve_mesh_uri(const sdf::Mesh& mesh, const std::string& world_file,
                             const std::string& object) {
  std::string uri = mesh.Uri();
  const std::string file_scheme = "file://";
  if (uri.rfind(file_scheme, 0) == 0) uri = uri.substr(file_scheme.size());
  if (uri.find("://") != std::string::npos) {
    throw data::ParseError::in_file(
        world_file, object + ": mesh URI '" + mesh.Uri() +
                        "' is not supported (use a path relative to the world file)");
  }
  std::filesystem::path p(uri);
  if (p.is_relative()) {
    const std::string& base = mesh.FilePath().empty() ? world_file : mesh.FilePath();
    p = std::filesystem::path(base).parent_path() / p;
  }
  return p.lexically_normal().string();
}

TriangleMesh geometry_mesh(const sdf::Geometry& g, const Eigen::Isometry3d& T,
                           const std::string& world_file, const std::string& object) {
  switch (g.Type()) {
    case sdf::GeometryType::BOX: {
      const auto s = g.BoxShape()->Size();
      return box_mesh({s.X(), s.Y(), s.Z()}, T);
    }
    case sdf::GeometryType::CYLINDER:
      return cylinder_mesh(g.CylinderShape()->Radius(), g.CylinderShape()->Length(), T);
    case sdf::GeometryType::SPHERE:
      return sphere_mesh(g.SphereShape()->Radius(), T);
    case sdf::GeometryType::PLANE: {
      const auto n = g.PlaneShape()->Normal();
      const auto s = g.PlaneShape()->Size();
      return plane_mesh({n.X(), n.Y(), n.Z()}, s.X(), s.Y(), T);
    }
    case sdf::GeometryType::MESH: {
      const sdf::Mesh& m = *g.MeshShape();
      if (!m.Submesh().empty()) {
        throw data::ParseError::in_file(world_file, object + ": mesh <submesh> is not supported");
      }
      const auto s = m.Scale();
      return detail::load_mesh_file(resolve_mesh_uri(m, world_file, object), {s.X(), s.Y(), s.Z()},
                                    T);
    }
    default:
      throw data::ParseError::in_file(
          world_file, object + ": geometry type '" + type_name(g.Type()) +
                          "' is not supported (box, cylinder, sphere, plane, mesh)");
  }
}

// A size of inf or nan, a scale of 0, a NaN in a mesh file or a box 1e30 m wide gave geometry
// Embree silently leaves out (or a ground truth with no patch): named instead.
void check_surface(const TriangleMesh& m, const std::string& file, const std::string& object) {
  for (const Eigen::Vector3f& v : m.vertices) {
    if (!(v.cwiseAbs().maxCoeff() <= mapping::kMaxAbsCoordinate)) {
      throw data::ParseError::in_file(
          file, object + ": a vertex is not finite or lies beyond +-1e6 m (check its sizes)");
    }
  }
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3f a = m.vertices[static_cast<std::size_t>(t.x())],
                          b = m.vertices[static_cast<std::size_t>(t.y())],
                          c = m.vertices[static_cast<std::size_t>(t.z())];
    if ((b - a).cross(c - a).squaredNorm() > 0.0f) return;
  }
  throw data::ParseError::in_file(file,
                                  object + ": the geometry has no surface (a size or scale of 0?)");
}

void add_model(const sdf::Model& model, const Eigen::Isometry3d& T_world_parent,
               const std::string& prefix, const std::string& file, World& world) {
  const Eigen::Isometry3d T_world_model = T_world_parent * pose_in_parent(model);
  const std::string name = prefix + model.Name();
  for (uint64_t l = 0; l < model.LinkCount(); ++l) {
    const sdf::Link& link = *model.LinkByIndex(l);
    const Eigen::Isometry3d T_world_link = T_world_model * pose_in_parent(link);
    for (uint64_t c = 0; c < link.CollisionCount(); ++c) {
      const sdf::Collision& col = *link.CollisionByIndex(c);
      const std::string object = name + "::" + link.Name() + "::" + col.Name();
      if (!col.Geom()) continue;
      WorldObject o{object,
                    geometry_mesh(*col.Geom(), T_world_link * pose_in_parent(col), file, object)};
      check_surface(o.mesh, file, object);
      world.objects.push_back(std::move(o));
    }
  }
  for (uint64_t m = 0; m < model.ModelCount(); ++m) {
    add_model(*model.ModelByIndex(m), T_world_model, name + "::", file, world);
  }
}

// libsdformat prints its errors (and a line of context for some) to stderr before it returns
// them, and the URDF parser it tries on a file that fails as SDF logs through console_bridge;
// the first error comes back in our one-line error instead.
struct QuietSdf {
  std::ostream* saved = sdf::Console::Instance()->GetMsgStream().GetStream();
  console_bridge::LogLevel saved_level = console_bridge::getLogLevel();
  QuietSdf() {
    sdf::Console::Instance()->GetMsgStream().SetStream(nullptr);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  }
  ~QuietSdf() {
    sdf::Console::Instance()->GetMsgStream().SetStream(saved);
    console_bridge::setLogLevel(saved_level);
  }
};

}  // namespace

World load_world(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw data::ParseError::in_file(path, "world file not found");
  }
  data::check_xml_depth(data::read_file(path), path);
  sdf::Root root;
  sdf::Errors errors;
  {
    QuietSdf quiet;
    errors = root.Load(path);
  }
  if (!errors.empty()) {
    const sdf::Error& e = errors.front();
    std::string msg = e.Message();
    for (char& ch : msg)
      if (ch == '\n') ch = ' ';
    if (e.LineNumber())
      throw data::ParseError::at_line(path, static_cast<std::size_t>(*e.LineNumber()), msg);
    throw data::ParseError::in_file(path, msg);
  }
  if (root.WorldCount() == 0) throw data::ParseError::in_file(path, "no <world> in the file");
  const sdf::World& w = *root.WorldByIndex(0);
  World world;
  world.name = w.Name();
  for (uint64_t m = 0; m < w.ModelCount(); ++m) {
    add_model(*w.ModelByIndex(m), Eigen::Isometry3d::Identity(), "", path, world);
  }
  if (world.objects.empty())
    throw data::ParseError::in_file(path, "the world has no collision geometry");
  return world;
}

}  // namespace strata::sim
