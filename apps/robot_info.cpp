// strata robot info: what the simulator and the exploration loop take from a URDF.

#include <cmath>
#include <cstdio>
#include <memory>
#include <strata/robot/robot_model.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <string>

#include "commands.hpp"

namespace strata::apps {
namespace {

void print_info(const std::string& path) {
  const robot::RobotModel m = robot::load_robot_model(path);
  std::printf("robot: %s (base link %s)\n", m.name().c_str(), m.base_link().c_str());
  std::printf("joints:\n");
  for (const robot::Joint& j : m.joints()) {
    const char* role = j.name == m.pan_joint().name
                           ? "  [pan]"
                           : (j.name == m.tilt_joint().name ? "  [tilt]" : "");
    std::printf("  %-24s %-10s %s -> %s", j.name.c_str(), robot::to_string(j.type),
                j.parent_link.c_str(), j.child_link.c_str());
    if (j.type == robot::JointType::revolute || j.type == robot::JointType::prismatic) {
      std::printf("  limits %.4g .. %.4g %s", j.lower, j.upper,
                  j.type == robot::JointType::prismatic ? "m" : "rad");
    } else if (j.type == robot::JointType::continuous) {
      std::printf("  unlimited");
    }
    std::printf("%s\n", role);
  }
  const robot::LaserSpec& l = m.laser();
  std::printf("pan joint: %s, tilt joint: %s\n", m.pan_joint().name.c_str(),
              m.tilt_joint().name.c_str());
  std::printf(
      "laser: %s on link %s: %d beams over %.1f deg (%.4g .. %.4g rad), range %.3g - %.3g m, "
      "noise %.3g m (mean %.3g), %.4g lines/s\n",
      l.name.c_str(), l.link.c_str(), l.samples, (l.max_angle - l.min_angle) * 180.0 / M_PI,
      l.min_angle, l.max_angle, l.min_range, l.max_range, l.noise_stddev, l.noise_mean,
      l.update_rate);
  const Eigen::Vector3d t = m.T_base_sensor().translation();
  std::printf("sensor at pan = tilt = 0: (%.4f, %.4f, %.4f) m in %s\n", t.x(), t.y(), t.z(),
              m.base_link().c_str());
  const robot::BodyBox& b = m.body();
  std::printf("footprint: %.3f x %.3f m (x %.3f .. %.3f, y %.3f .. %.3f)\n", b.max.x() - b.min.x(),
              b.max.y() - b.min.y(), b.min.x(), b.max.x(), b.min.y(), b.max.y());
  std::printf(
      "height: %.3f m above the ground contact (ground at z = %.3f in %s), %zu ground contacts\n",
      m.height(), m.ground_z(), m.base_link().c_str(), m.ground_contacts().size());
  const data::TiltScanPattern p = robot::scan_pattern_for(l);
  const std::string fit = robot::validate(p, m);
  std::printf(
      "scan pattern: %d pan angles x %d tilts (%.0f .. %.0f deg) x %d beams = %d beams%s%s\n",
      p.pan_count, data::tilt_steps(p), p.tilt_min * 180.0 / M_PI, p.tilt_max * 180.0 / M_PI,
      p.beams, p.pan_count * data::tilt_steps(p) * p.beams,
      fit.empty() ? "" : "; does not fit: ", fit.c_str());
}

}  // namespace

void add_robot(CLI::App& app) {
  CLI::App* robot = app.add_subcommand("robot", "Inspect robot descriptions (URDF)");
  robot->require_subcommand(1);
  auto path = std::make_shared<std::string>();
  CLI::App* info =
      robot->add_subcommand("info", "Joints, pan/tilt, laser, footprint and height of a URDF");
  info->add_option("urdf", *path, "Robot description (.urdf)")->required();
  info->callback([path] { print_info(*path); });
}

}  // namespace strata::apps
