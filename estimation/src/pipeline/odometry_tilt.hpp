#pragma once
// Internal: poses that keep the roll and pitch odometry measured, and the check that the
// odometry's roll and pitch, which tilt_from_odometry inserts scans with, are measured at all.

#include <Eigen/Geometry>
#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/estimation/mcl.hpp>

namespace strata::estimation::detail {

/// The rotation of `T` with its heading taken out: its roll and pitch.
Eigen::Matrix3d tilt_of(const Eigen::Isometry3d& T);

/// The MCL estimate's planar pose with the prediction's height, roll and pitch: those come from
/// measurement (IMU, wheels) and are better than the terrain under a particle.
Eigen::Isometry3d planar_update(const PoseEstimate& e, const Eigen::Isometry3d& T_pred);

/// T's position and heading with the roll and pitch that `T_odom_base` measured against gravity.
Eigen::Isometry3d with_tilt_of(const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_odom_base);

/// Compares, scan by scan, the tilt registration found with the odometry's.
class OdometryTiltCheck {
 public:
  /// Sets r.tilt_disagreement (the angle between the two tilts) and counts the scan in
  /// `counts`; the first scan more than 3 degrees off gets r.warning, naming
  /// pipeline.tilt_from_odometry.
  void check(const Eigen::Isometry3d& T_registered, const Eigen::Isometry3d& T_odom_base,
             ScanReport& r, PipelineCounts& counts);

 private:
  bool warned_ = false;
};

}  // namespace strata::estimation::detail
