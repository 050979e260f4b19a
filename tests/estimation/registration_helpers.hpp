#pragma once
// Shared by the registration tests: pose errors and small text-file readers for references.

#include <Eigen/Geometry>
#include <fstream>
#include <stdexcept>
#include <strata/estimation/register_scan_to_map.hpp>
#include <strata/estimation/registration_map_layer.hpp>
#include <string>
#include <vector>

namespace strata::test {

struct PoseError {
  double translation_m = 0.0;
  double rotation_deg = 0.0;
};

/// Error of `T_est` against `T_ref` as Delta = T_ref^-1 T_est (the fast_gicp convention).
inline PoseError pose_error(const Eigen::Isometry3d& T_ref, const Eigen::Isometry3d& T_est) {
  const Eigen::Isometry3d d = T_ref.inverse() * T_est;
  return {d.translation().norm(), Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI};
}

/// A 4x4 row-major matrix of whitespace-separated numbers (the first 16 in the file).
inline Eigen::Isometry3d read_matrix4(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) {
    if (!(in >> m(i / 4, i % 4))) throw std::runtime_error("short matrix in " + path);
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(m.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

/// x, y, z [m], roll, pitch, yaw [rad] as T = Translation * Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Isometry3d make_pose(double x, double y, double z, double roll, double pitch,
                                   double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

/// Points given in the map frame, seen from `sensor` (unrotated), registered to the map as the
/// mapping pipeline registers (no coarse stage) from the truth moved by `offset` [m].
inline estimation::RegistrationResult register_seen_from(
    const std::vector<Eigen::Vector3f>& world, const Eigen::Vector3d& sensor,
    const mapping::MlsMap& map, const estimation::RegistrationMapLayer& layer,
    const Eigen::Vector3d& offset, estimation::RegistrationParams params = {}) {
  std::vector<Eigen::Vector3f> scan;
  for (const Eigen::Vector3f& w : world) scan.push_back(w - sensor.cast<float>());
  params.coarse.method = estimation::CoarseMethod::none;
  const Eigen::Isometry3d start(Eigen::Translation3d{sensor + offset});
  return estimation::register_scan_to_map(scan, map, layer, start, params);
}

}  // namespace strata::test
