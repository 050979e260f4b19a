#pragma once
/// @file Assembling a 3D scan from the lines of a pan-tilt laser by forward kinematics.

#include <Eigen/Core>
#include <strata/data/scan.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <vector>

namespace strata::robot {

/// Collects laser lines taken at known joint positions into one scan in the robot's sensor frame
/// (RobotModel::T_base_sensor): p_sensor = T_sensor_base T_base_laser(pan, tilt) (r d_i), d_i the
/// beam directions. Returns outside [min_range, max_range] and non-finite ranges give no point.
class ScanAssembler {
 public:
  explicit ScanAssembler(const RobotModel& model);

  /// Adds one line: `ranges` [m], one per beam of the laser.
  /// @throws std::invalid_argument when ranges.size() differs from the laser's samples.
  void add_line(const LineCommand& joints, const std::vector<float>& ranges);

  /// The points so far (sensor frame).
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// Moves the points into a scan posed at T_world_base * T_base_sensor.
  data::Scan finish(const Eigen::Isometry3d& T_world_base, double stamp);

 private:
  const RobotModel* model_;
  std::vector<Eigen::Vector3f> directions_;
  Eigen::Isometry3d T_sensor_base_;
  std::vector<Eigen::Vector3f> points_;
};

}  // namespace strata::robot
