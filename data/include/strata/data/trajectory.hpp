#pragma once
/// @file A timed sequence of poses, and the TUM trajectory format.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace strata::data {

/// A pose at a time, stored as the TUM numbers themselves so that a file round trip is exact.
struct StampedPose {
  double stamp = 0.0;                                               ///< [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< Body origin in world [m].
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< World <- body, unit.

  /// T_world_body as an isometry.
  Eigen::Isometry3d T_world_body() const { return Eigen::Translation3d(position) * orientation; }
  static StampedPose from(double stamp, const Eigen::Isometry3d& T_world_body) {
    return {stamp, T_world_body.translation(), Eigen::Quaterniond(T_world_body.rotation())};
  }
};

/// Poses in time order. A value type.
struct Trajectory {
  std::vector<StampedPose> poses;
};

/// Reads a TUM file: one pose per line, `stamp tx ty tz qx qy qz qw`; `#` starts a comment.
/// @throws ParseError naming file and line on a malformed line, a non-unit quaternion (norm off by
/// more than 1e-3; one off by more than 1e-9 is normalised) or a stamp that goes backwards.
Trajectory read_tum(const std::string& path);

/// Writes a TUM file atomically, with full double precision so that a round trip is exact.
void write_tum(const std::string& path, const Trajectory& trajectory);

}  // namespace strata::data
