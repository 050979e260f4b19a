#pragma once
/// @file The 2D laser of a robot, as a Gazebo `<sensor type="ray">` block describes it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

namespace strata::robot {

/// A single-line laser range finder. Beams lie in the x-y plane of the sensor frame, beam i at
/// angle min_angle + i (max_angle - min_angle) / (samples - 1) from x towards y.
/// Defaults: SICK LMS 200 as in the paper (181 beams over 180 degrees, 0.1-30 m, 1 cm noise).
struct LaserSpec {
  std::string link;              ///< URDF link the sensor is attached to (`reference`).
  std::string name = "laser";    ///< Sensor name from the block.
  int samples = 181;             ///< Beams per line.
  double min_angle = -M_PI / 2;  ///< First beam [rad].
  double max_angle = M_PI / 2;   ///< Last beam [rad].
  double min_range = 0.1;        ///< Closer returns are invalid [m].
  double max_range = 30.0;       ///< Farther returns are invalid [m].
  double noise_mean = 0.0;       ///< Gaussian range noise mean [m].
  double noise_stddev = 0.01;    ///< Gaussian range noise standard deviation [m].
  double update_rate = 75.0;     ///< Lines per second [Hz].
  /// The sensor frame in the link frame (the block's `<pose>`).
  Eigen::Isometry3d T_link_sensor = Eigen::Isometry3d::Identity();
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const LaserSpec& spec);

/// Unit beam directions of one line in the sensor frame, in beam order.
/// @throws std::invalid_argument when validate(spec) reports a problem.
std::vector<Eigen::Vector3f> beam_directions(const LaserSpec& spec);

}  // namespace strata::robot
