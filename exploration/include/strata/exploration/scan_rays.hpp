#pragma once
/// @file The rays of the robot's full 3D scan, and the pose of the robot standing at a viewpoint.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/robot/robot_model.hpp>
#include <vector>

namespace strata::exploration {

/// Every beam of one 3D scan in the base frame: the laser's origin and unit direction at the pan
/// and tilt of its line (forward kinematics, RobotModel::T_base_laser), lines in the order of
/// robot::scan_lines, beams in laser order. 58,644 rays for the paper's pattern.
struct ScanRays {
  std::vector<Eigen::Vector3f> origin;     ///< Base frame [m].
  std::vector<Eigen::Vector3f> direction;  ///< Base frame, unit.
  double min_range = 0.0;                  ///< The laser's: closer returns are invalid [m].
  double max_range = 30.0;                 ///< The laser's [m].
  double ground_z = 0.0;                   ///< Height of the ground contact in the base frame [m].

  std::size_t size() const { return direction.size(); }
};

/// The rays of `pattern` (its pan count and tilt sweep; beams, field of view and range are the
/// laser's own, as robot::scan_pattern_for makes them) for `model`.
/// @throws std::invalid_argument when the robot cannot scan the pattern.
ScanRays scan_rays(const robot::RobotModel& model, const data::TiltScanPattern& pattern = {});

/// Height of the sensor (laser at zero pan and tilt) above the ground contact [m].
double sensor_height(const robot::RobotModel& model);

/// T_world_base of the robot standing on patch `ref`, heading `yaw` [rad]: its ground contact
/// on the patch top at the cell centre, roll and pitch those of the plane through the patch and
/// its neighbours (estimation::pose_on_terrain), the base origin -ground_z() above the contact
/// along the plane's normal. nullopt when the map has no such patch.
std::optional<Eigen::Isometry3d> standing_pose(const mapping::MlsMap& map,
                                               const mapping::PatchRef& ref, double yaw,
                                               const robot::RobotModel& model);

}  // namespace strata::exploration
