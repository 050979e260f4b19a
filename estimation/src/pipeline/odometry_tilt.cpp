#include "odometry_tilt.hpp"

#include <cmath>
#include <string>

namespace strata::estimation::detail {
namespace {

// Registration's tilt and the odometry's disagree by more than this [rad]: the odometry's roll
// and pitch are likely not measured (planar odometry says 0 on every slope). Registration's own
// tilt is off by some tenths of a degree, at most 2.1 degrees in 2,200 scans of seeds 1-24 on
// indoor.sdf with the simulator's exact tilt. Only the first disagreement is telling: the scan
// then goes in with the odometry's tilt, and registration of the next ones against that part of
// the map finds less of it (PipelineTilt.PlanarOdometryOnATiltedBaseIsReported).
constexpr double kTiltDisagreement = 3.0 * M_PI / 180.0;

Eigen::Matrix3d rot_z(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The rotation `heading` [rad] about the vertical followed by the roll and pitch of `T_tilt`.
Eigen::Matrix3d with_heading(double heading, const Eigen::Isometry3d& T_tilt) {
  return rot_z(heading) * tilt_of(T_tilt);
}

}  // namespace

Eigen::Matrix3d tilt_of(const Eigen::Isometry3d& T) { return rot_z(-yaw_of(T)) * T.linear(); }

Eigen::Isometry3d planar_update(const PoseEstimate& e, const Eigen::Isometry3d& T_pred) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = with_heading(e.yaw, T_pred);
  T.translation() = Eigen::Vector3d(e.x, e.y, T_pred.translation().z());
  return T;
}

Eigen::Isometry3d with_tilt_of(const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_odom_base) {
  Eigen::Isometry3d out = T;
  out.linear() = with_heading(yaw_of(T), T_odom_base);
  return out;
}

// Registration found the scan's roll and pitch on its own before the odometry's replace them:
// where they disagree by more than registration errs, the odometry does not measure them.
void OdometryTiltCheck::check(const Eigen::Isometry3d& T_registered,
                              const Eigen::Isometry3d& T_odom_base, ScanReport& r,
                              PipelineCounts& counts) {
  // The angle between the two tilts, their headings taken out.
  r.tilt_disagreement =
      Eigen::AngleAxisd(tilt_of(T_registered).transpose() * tilt_of(T_odom_base)).angle();
  ++counts.tilt_checks;
  if (!(r.tilt_disagreement > kTiltDisagreement)) return;
  ++counts.tilt_disagreements;
  if (warned_) return;
  warned_ = true;
  r.warning = "registration puts this scan " +
              std::to_string(r.tilt_disagreement * 180.0 / M_PI).substr(0, 4) +
              " deg off the odometry's roll and pitch, which it goes in with; if the odometry is "
              "planar, set pipeline.tilt_from_odometry: false";
}

}  // namespace strata::estimation::detail
