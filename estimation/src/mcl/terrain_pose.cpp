#include <Eigen/Dense>
#include <cmath>
#include <strata/estimation/terrain_pose.hpp>

namespace strata::estimation {

std::optional<mapping::PatchRef> level_at(const mapping::MlsMap& map, double x, double y,
                                          double z) {
  const mapping::CellIndex c = map.cell_at(x, y);
  const auto i = mapping::closest_level(map.patches(c), static_cast<float>(z),
                                        static_cast<float>(map.params().max_neighbour_dz));
  if (!i) return std::nullopt;
  return mapping::PatchRef{c, *i};
}

std::optional<Eigen::Isometry3d> pose_on_terrain(const mapping::MlsMap& map, double x, double y,
                                                 double yaw, double z_hint) {
  const auto ref = level_at(map, x, y, z_hint);
  if (!ref) return std::nullopt;
  const mapping::Patch& p = map.patches(ref->cell)[ref->index];
  // Plane z = a dx + b dy + c through the patch and the neighbours that exist.
  const double r = map.resolution();
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atz = Eigen::Vector3d::Zero();
  auto add = [&](double dx, double dy, double dz) {
    const Eigen::Vector3d row(dx, dy, 1.0);
    AtA += row * row.transpose();
    Atz += row * dz;
  };
  add(0.0, 0.0, 0.0);
  int used = 1;
  for (const auto& off : mapping::kNeighbourOffsets) {
    const mapping::CellIndex c{ref->cell.x + off[0], ref->cell.y + off[1]};
    // A wall's or a crate's top is no ground; a vertical patch level with the patch is: a
    // ramp's plank seen from above and below is a row of vertical patches, and skipping them
    // left a robot on it level in MCL's eyes, its laser lines pitched 14 degrees off and the
    // estimate dragged half a metre along the bridge.
    if (const auto i = mapping::neighbour_in(map, p, c)) {
      const mapping::Patch& q = map.patches(c)[*i];
      if (q.is_vertical() && std::abs(q.mean - p.mean) > mapping::kLevelTops) continue;
      add(off[0] * r, off[1] * r, static_cast<double>(q.mean) - p.mean);
      ++used;
    }
  }
  Eigen::Vector3d normal(0.0, 0.0, 1.0);
  if (used >= 3 && std::abs(AtA.determinant()) > 1e-12) {
    const Eigen::Vector3d abc = AtA.ldlt().solve(Atz);
    normal = Eigen::Vector3d(-abc.x(), -abc.y(), 1.0).normalized();
  }
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d ex = (heading - heading.dot(normal) * normal).normalized();
  Eigen::Matrix3d R;
  R.col(0) = ex;
  R.col(1) = normal.cross(ex);
  R.col(2) = normal;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(x, y, p.mean);
  return T;
}

}  // namespace strata::estimation
