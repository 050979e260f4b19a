#include <cmath>
#include <stdexcept>
#include <strata/robot/scan_assembler.hpp>
#include <string>

namespace strata::robot {

ScanAssembler::ScanAssembler(const RobotModel& model)
    : model_(&model),
      directions_(beam_directions(model.laser())),
      T_sensor_base_(model.T_base_sensor().inverse()) {}

void ScanAssembler::add_line(const LineCommand& joints, const std::vector<float>& ranges) {
  if (ranges.size() != directions_.size()) {
    throw std::invalid_argument("ScanAssembler::add_line: " + std::to_string(ranges.size()) +
                                " ranges for a laser with " + std::to_string(directions_.size()) +
                                " beams");
  }
  const LaserSpec& laser = model_->laser();
  const Eigen::Isometry3f T_sensor_laser =
      (T_sensor_base_ * model_->T_base_laser(joints.pan, joints.tilt)).cast<float>();
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const float r = ranges[i];
    if (!std::isfinite(r) || r < laser.min_range || r > laser.max_range) continue;
    points_.push_back(T_sensor_laser * (r * directions_[i]));
  }
}

data::Scan ScanAssembler::finish(const Eigen::Isometry3d& T_world_base, double stamp) {
  data::Scan scan;
  scan.points = std::move(points_);
  points_.clear();
  scan.T_world_sensor = T_world_base * model_->T_base_sensor();
  scan.stamp = stamp;
  return scan;
}

}  // namespace strata::robot
