#pragma once
// Reading the laser specification from a URDF's Gazebo extension block.

#include <strata/robot/laser_spec.hpp>
#include <string>

class TiXmlElement;

namespace strata::robot::detail {

/// Finds the one `<gazebo reference="LINK"><sensor type="ray">` (or "gpu_ray") under `robot`
/// and reads samples, angles, range, noise, update rate and pose.
/// @throws data::ParseError naming `file` when there is none, more than one, or a bad value.
LaserSpec parse_gazebo_ray_sensor(const TiXmlElement& robot, const std::string& file);

}  // namespace strata::robot::detail
