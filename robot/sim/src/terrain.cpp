#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <strata/sim/terrain.hpp>

namespace strata::sim {

double yaw_of(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x = T.linear().col(0);
  return std::atan2(x.y(), x.x());
}

TerrainQuery rest_on_terrain(const RayCaster& world, const robot::RobotModel& model, double x,
                             double y, double yaw, const std::vector<double>& z_from,
                             double depth) {
  const std::vector<Eigen::Vector3d>& contacts = model.ground_contacts();
  if (z_from.size() != contacts.size()) {
    throw std::invalid_argument("rest_on_terrain: " + std::to_string(z_from.size()) +
                                " start heights for " + std::to_string(contacts.size()) +
                                " contacts");
  }
  const double c = std::cos(yaw), s = std::sin(yaw);
  TerrainQuery q;
  TerrainPose pose;
  const Eigen::Vector3f down(0.0f, 0.0f, -1.0f);
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const double u = contacts[i].x(), v = contacts[i].y();
    const double wx = x + c * u - s * v, wy = y + s * u + c * v;
    const Eigen::Vector3f origin(static_cast<float>(wx), static_cast<float>(wy),
                                 static_cast<float>(z_from[i]));
    const auto hit = world.cast(origin, down, 0.0f, static_cast<float>(depth));
    char where[96];
    std::snprintf(where, sizeof where, "contact %zu at (%.2f, %.2f)", i, wx, wy);
    if (!hit) {
      q.problem = std::string(where) + ": no ground within " + std::to_string(depth) +
                  " m below z " + std::to_string(z_from[i]);
      return q;
    }
    if (hit->from_inside(down)) {
      q.problem = std::string(where) + ": inside '" + world.object_name(hit->object) + "'";
      q.inside_geometry = true;
      return q;
    }
    const double h = z_from[i] - hit->distance;
    pose.contact_heights.push_back(h);
    const Eigen::Vector3d row(1.0, u, v);
    AtA += row * row.transpose();
    Atb += row * h;
  }
  const Eigen::Vector3d abc = AtA.ldlt().solve(Atb);  // z = a + b u + c v
  // Base axes: x along the plane in the heading direction, z the plane normal.
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d ex = Eigen::Vector3d(1.0, 0.0, abc[1]).normalized();
  const Eigen::Vector3d ez = Eigen::Vector3d(-abc[1], -abc[2], 1.0).normalized();
  Eigen::Matrix3d R;
  R.col(0) = ex;
  R.col(1) = ez.cross(ex);
  R.col(2) = ez;
  pose.T_world_base.linear() = R_yaw * R;
  // The contacts (base z = ground_z) lie on the plane: origin = plane point - ground_z * normal.
  const Eigen::Vector3d on_plane(x, y, abc[0]);
  pose.T_world_base.translation() = on_plane - model.ground_z() * (R_yaw * ez);
  pose.slope = std::acos(std::min(1.0, ez.z()));
  q.pose = pose;
  return q;
}

}  // namespace strata::sim
