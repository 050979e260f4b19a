#include <strata/estimation/terrain_pose.hpp>
#include <strata/exploration/scan_rays.hpp>
#include <strata/robot/scan_pattern.hpp>

namespace strata::exploration {

ScanRays scan_rays(const robot::RobotModel& model, const data::TiltScanPattern& pattern) {
  const auto lines = robot::scan_lines(robot::scan_pattern_for(model.laser(), pattern), model);
  const std::vector<Eigen::Vector3f> beams = robot::beam_directions(model.laser());
  ScanRays rays;
  rays.min_range = model.laser().min_range;
  rays.max_range = model.laser().max_range;
  rays.ground_z = model.ground_z();
  rays.origin.reserve(lines.size() * beams.size());
  rays.direction.reserve(lines.size() * beams.size());
  for (const robot::LineCommand& line : lines) {
    const Eigen::Isometry3f T = model.T_base_laser(line.pan, line.tilt).cast<float>();
    for (const Eigen::Vector3f& b : beams) {
      rays.origin.push_back(T.translation());
      rays.direction.push_back((T.linear() * b).normalized());
    }
  }
  return rays;
}

double sensor_height(const robot::RobotModel& model) {
  return model.T_base_sensor().translation().z() - model.ground_z();
}

std::optional<Eigen::Isometry3d> standing_pose(const mapping::MlsMap& map,
                                               const mapping::PatchRef& ref, double yaw,
                                               const robot::RobotModel& model) {
  const mapping::PatchRange cell = map.patches(ref.cell);
  if (ref.index < 0 || ref.index >= cell.size()) return std::nullopt;
  const Eigen::Vector2d c = map.cell_center(ref.cell);
  auto T = estimation::pose_on_terrain(map, c.x(), c.y(), yaw, cell[ref.index].mean);
  if (!T) return std::nullopt;
  T->translation() -= model.ground_z() * T->linear().col(2);
  return T;
}

}  // namespace strata::exploration
