#include <gtest/gtest.h>

#include <fstream>
#include <strata/data/parse_error.hpp>
#include <strata/sim/ray_caster.hpp>
#include <strata/sim/shapes.hpp>
#include <strata/sim/world.hpp>

#include "robot/sim_worlds.hpp"
#include "test_support.hpp"

namespace strata::sim {
namespace {

const Eigen::Vector3f kDown(0, 0, -1);

float top_at(const RayCaster& rc, float x, float y) {
  const auto hit = rc.cast({x, y, 50.0f}, kDown, 0.0f, 100.0f);
  return hit ? 50.0f - hit->distance : -INFINITY;
}

TEST(World, PrimitivesAndPosesAreWhereTheSdfPutsThem) {
  const auto dir = test::temp_dir("world");
  // An OBJ unit square at z = 0 and an ASCII STL triangle, scaled and posed by the SDF.
  std::ofstream(dir / "square.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
  std::ofstream(dir / "tri.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  const std::string models =
      test::model_xml("box", test::pose_xml(0, 0, 0.5, 0, 0, M_PI / 4), test::box_xml(1, 1, 1)) +
      test::model_xml("cyl", test::pose_xml(5, 0, 1),
                      "<cylinder><radius>0.5</radius><length>2</length></cylinder>") +
      test::model_xml("ball", test::pose_xml(0, 5, 3), "<sphere><radius>1</radius></sphere>") +
      test::model_xml("ground", test::pose_xml(0, 0, -1),
                      "<plane><normal>0 0 1</normal><size>40 40</size></plane>") +
      test::model_xml("tile", test::pose_xml(10, 10, 0.3),
                      "<mesh><uri>square.obj</uri><scale>2 2 1</scale></mesh>") +
      test::model_xml("tri", test::pose_xml(-10, -10, 0.7), "<mesh><uri>tri.stl</uri></mesh>") +
      // Nested model: the inner box sits at outer pose + inner pose.
      "<model name=\"outer\"><static>true</static>" + test::pose_xml(-10, 10, 0) +
      test::model_xml("inner", test::pose_xml(0, 0, 2), test::box_xml(1, 1, 1)) + "</model>\n";
  const World w = load_world(test::write_world(dir, "prims.sdf", models));
  ASSERT_EQ(w.objects.size(), 7u);
  EXPECT_EQ(w.objects[0].name, "box::link::collision");
  EXPECT_EQ(w.objects.back().name, "outer::inner::link::collision");
  const RayCaster rc(w);
  EXPECT_NEAR(top_at(rc, 0.6f, 0.0f), 1.0f, 1e-4);   // inside the 45-degree box's diamond
  EXPECT_NEAR(top_at(rc, 0.6f, 0.6f), -1.0f, 1e-4);  // outside it: the plane
  EXPECT_NEAR(top_at(rc, 5.4f, 0.0f), 2.0f, 1e-4);
  EXPECT_NEAR(top_at(rc, 0.0f, 5.0f), 4.0f, 1e-3);
  EXPECT_NEAR(top_at(rc, 11.9f, 11.9f), 0.3f, 1e-4);  // scaled mesh reaches x, y = 12
  EXPECT_NEAR(top_at(rc, 12.1f, 11.9f), -1.0f, 1e-4);
  EXPECT_NEAR(top_at(rc, -9.8f, -9.8f), 0.7f, 1e-4);
  EXPECT_NEAR(top_at(rc, -10.0f, 10.0f), 2.5f, 1e-4);
  EXPECT_EQ(rc.object_name(rc.cast({5, 0, 50}, kDown, 0, 100)->object), "cyl::link::collision");
  // Outward normals: from above the box's top faces up; from inside, the hit is from behind.
  const auto outside = rc.cast({0, 0, 3}, kDown, 0, 10);
  ASSERT_TRUE(outside);
  EXPECT_FALSE(outside->from_inside(kDown));
  const auto inside = rc.cast({0, 0, 0.5f}, kDown, 0, 10);
  ASSERT_TRUE(inside);
  EXPECT_TRUE(inside->from_inside(kDown));
  EXPECT_NEAR(w.bounds().max().z(), 4.0, 1e-3);
}

void expect_world_error(const std::string& path, const std::string& needle) {
  try {
    load_world(path);
    FAIL() << "no error";
  } catch (const data::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(World, BadWorldsFailClearly) {
  const auto dir = test::temp_dir("world");
  // A world of one model `name` with one collision of `geometry`.
  const auto bad_geometry = [&](const std::string& file, const std::string& name,
                                const std::string& geometry, const std::string& needle) {
    expect_world_error(test::write_world(dir, file, test::model_xml(name, "", geometry)), needle);
  };
  bad_geometry("capsule.sdf", "pill", "<capsule><radius>1</radius><length>1</length></capsule>",
               "pill::link::collision: geometry type 'capsule' is not supported");
  bad_geometry("nomesh.sdf", "m", "<mesh><uri>missing.obj</uri></mesh>", "missing.obj");
  std::ofstream(dir / "garbage.stl") << "this is not a mesh";
  bad_geometry("badmesh.sdf", "m", "<mesh><uri>garbage.stl</uri></mesh>", "garbage.stl");
  std::ofstream(dir / "broken.sdf") << "<sdf version=\"1.7\"><world name=\"w\"><model name=\"m\">";
  expect_world_error((dir / "broken.sdf").string(), "broken.sdf");
  expect_world_error((dir / "absent.sdf").string(), "not found");
  // Geometry Embree would leave out without a word, or a ground truth of no patch.
  bad_geometry("inf.sdf", "ball", "<sphere><radius>inf</radius></sphere>",
               "ball::link::collision: a vertex is not finite or lies beyond +-1e6 m");
  bad_geometry("vast.sdf", "slab", "<box><size>1e30 1e30 1</size></box>",
               "slab::link::collision: a vertex is not finite");
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  bad_geometry("flat.sdf", "m", "<mesh><uri>tri.obj</uri><scale>0 0 0</scale></mesh>",
               "m::link::collision: the geometry has no surface");
}

TEST(Shapes, MeshesAreClosedWithOutwardNormals) {
  const Eigen::Isometry3d T(Eigen::Translation3d(1, 2, 3));
  for (const TriangleMesh& m :
       {box_mesh({1, 2, 3}, T), cylinder_mesh(0.5, 2, T), sphere_mesh(1, T)}) {
    // Closed and outward: the signed volume (divergence theorem) is positive.
    double volume = 0;
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d a =
          m.vertices[static_cast<std::size_t>(t[0])].cast<double>() - T.translation();
      const Eigen::Vector3d b =
          m.vertices[static_cast<std::size_t>(t[1])].cast<double>() - T.translation();
      const Eigen::Vector3d c =
          m.vertices[static_cast<std::size_t>(t[2])].cast<double>() - T.translation();
      volume += a.dot(b.cross(c)) / 6.0;
    }
    EXPECT_GT(volume, 0.0);
  }
  double box_volume = 0;
  const TriangleMesh b = box_mesh({1, 2, 3}, Eigen::Isometry3d::Identity());
  for (const auto& t : b.triangles) {
    box_volume += b.vertices[static_cast<std::size_t>(t[0])].cast<double>().dot(
                      b.vertices[static_cast<std::size_t>(t[1])].cast<double>().cross(
                          b.vertices[static_cast<std::size_t>(t[2])].cast<double>())) /
                  6.0;
  }
  EXPECT_NEAR(box_volume, 6.0, 1e-5);
}

}  // namespace
}  // namespace strata::sim
