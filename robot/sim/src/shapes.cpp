#include <cmath>
#include <stdexcept>
#include <strata/sim/shapes.hpp>
#include <string>

namespace strata::sim {
namespace {

int add_vertex(TriangleMesh& m, const Eigen::Isometry3d& T, const Eigen::Vector3d& p) {
  m.vertices.push_back((T * p).cast<float>());
  return static_cast<int>(m.vertices.size() - 1);
}

}  // namespace

void TriangleMesh::append(const TriangleMesh& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const Eigen::Vector3i& t : other.triangles)
    triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

Eigen::AlignedBox3d World::bounds() const {
  Eigen::AlignedBox3d box;
  for (const WorldObject& o : objects) {
    for (const Eigen::Vector3f& v : o.mesh.vertices) box.extend(v.cast<double>());
  }
  return box;
}

TriangleMesh box_mesh(const Eigen::Vector3d& size, const Eigen::Isometry3d& T) {
  if (!(size.minCoeff() > 0.0)) throw std::invalid_argument("box_mesh: sizes must be > 0");
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    add_vertex(m, T,
               Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z()));
  }
  // Two triangles per face, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

TriangleMesh cylinder_mesh(double radius, double length, const Eigen::Isometry3d& T, int segments) {
  if (!(radius > 0.0) || !(length > 0.0) || segments < 3) {
    throw std::invalid_argument("cylinder_mesh: radius and length must be > 0, segments >= 3");
  }
  TriangleMesh m;
  const double hz = 0.5 * length;
  const int bottom = add_vertex(m, T, {0, 0, -hz});
  const int top = add_vertex(m, T, {0, 0, hz});
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    add_vertex(m, T, {radius * std::cos(a), radius * std::sin(a), -hz});
    add_vertex(m, T, {radius * std::cos(a), radius * std::sin(a), hz});
  }
  for (int i = 0; i < segments; ++i) {
    const int b0 = 2 + 2 * i, t0 = b0 + 1;
    const int b1 = 2 + 2 * ((i + 1) % segments), t1 = b1 + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(top, t0, t1);
  }
  return m;
}

TriangleMesh sphere_mesh(double radius, const Eigen::Isometry3d& T, int rings) {
  if (!(radius > 0.0) || rings < 2)
    throw std::invalid_argument("sphere_mesh: radius must be > 0, rings >= 2");
  TriangleMesh m;
  const int segments = 2 * rings;
  for (int r = 0; r <= rings; ++r) {
    const double polar = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double az = 2.0 * M_PI * s / segments;
      add_vertex(m, T,
                 radius * Eigen::Vector3d(std::sin(polar) * std::cos(az),
                                          std::sin(polar) * std::sin(az), std::cos(polar)));
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments;
      const int c = a + segments, d = b + segments;
      if (r > 0) m.triangles.emplace_back(a, c, b);
      if (r < rings - 1) m.triangles.emplace_back(b, c, d);
    }
  }
  return m;
}

TriangleMesh plane_mesh(const Eigen::Vector3d& normal, double sx, double sy,
                        const Eigen::Isometry3d& T) {
  if (!(sx > 0.0) || !(sy > 0.0) || !(normal.norm() > 0.0)) {
    throw std::invalid_argument("plane_mesh: size must be > 0 and the normal non-zero");
  }
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n);
  const Eigen::Isometry3d T_plane = T * Eigen::Isometry3d(q);
  TriangleMesh m;
  add_vertex(m, T_plane, {-0.5 * sx, -0.5 * sy, 0});
  add_vertex(m, T_plane, {0.5 * sx, -0.5 * sy, 0});
  add_vertex(m, T_plane, {0.5 * sx, 0.5 * sy, 0});
  add_vertex(m, T_plane, {-0.5 * sx, 0.5 * sy, 0});
  m.triangles.emplace_back(0, 1, 2);
  m.triangles.emplace_back(0, 2, 3);
  return m;
}

}  // namespace strata::sim
