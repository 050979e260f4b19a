#include "sim_node_config.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace strata_sim_node {
namespace {

// A parameter that is absent takes the default; one of the wrong type is an error rather than
// silently the default (`_noise:=0` is an int, not a bool).
template <class T>
T param(const ros::NodeHandle& pnh, const std::string& name, T fallback, const char* type) {
  if (!pnh.hasParam(name)) return fallback;
  T value;
  if (!pnh.getParam(name, value)) throw std::runtime_error("~" + name + " must be " + type);
  return value;
}

double finite_param(const ros::NodeHandle& pnh, const std::string& name, double fallback) {
  const double v = param(pnh, name, fallback, "a number");
  if (!std::isfinite(v)) throw std::runtime_error("~" + name + " must be finite");
  return v;
}

}  // namespace

SimNodeConfig read_sim_node_config(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  SimNodeConfig c;
  c.world = param(pnh, "world", std::string(), "a string (the SDF world file)");
  if (c.world.empty())
    throw std::runtime_error("~world is not set: give the SDF world file (_world:=<path>)");
  if (!std::filesystem::is_regular_file(c.world))
    throw std::runtime_error("~world: no such file '" + c.world + "'");
  c.start_x = finite_param(pnh, "start_x", c.start_x);
  c.start_y = finite_param(pnh, "start_y", c.start_y);
  c.start_yaw = finite_param(pnh, "start_yaw", c.start_yaw);
  const int seed = param(pnh, "seed", static_cast<int>(c.seed), "an integer");
  if (seed < 0) throw std::runtime_error("~seed must be >= 0, not " + std::to_string(seed));
  c.seed = static_cast<std::uint64_t>(seed);
  c.noise = param(pnh, "noise", c.noise, "a bool (true or false)");
  c.real_time_factor = finite_param(pnh, "real_time_factor", c.real_time_factor);
  if (!(c.real_time_factor > 0.0))
    throw std::runtime_error("~real_time_factor must be > 0, not " +
                             std::to_string(c.real_time_factor));
  c.cmd_vel_timeout = finite_param(pnh, "cmd_vel_timeout", c.cmd_vel_timeout);
  if (!(c.cmd_vel_timeout > 0.0))
    throw std::runtime_error("~cmd_vel_timeout must be > 0 s, not " +
                             std::to_string(c.cmd_vel_timeout));
  const std::string mode = param(pnh, "scan_mode", std::string("lines"), "a string");
  try {
    c.scan_mode = strata::ros::scan_mode_from_string(mode);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("~scan_mode: ") + e.what());
  }

  c.robot = param(pnh, "robot", std::string(), "a string (the URDF file)");
  if (!c.robot.empty()) {
    std::ifstream in(c.robot);
    std::stringstream text;
    if (in) text << in.rdbuf();
    if (!in || text.str().empty())
      throw std::runtime_error("~robot: cannot read the URDF file '" + c.robot + "'");
    c.robot_description = text.str();
  } else if (!nh.getParam("robot_description", c.robot_description) ||
             c.robot_description.empty()) {
    throw std::runtime_error(
        "no robot: set ~robot (a URDF file) or the robot_description parameter (its text)");
  }
  return c;
}

}  // namespace strata_sim_node
