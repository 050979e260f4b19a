#include "gazebo_sensor.hpp"

#include <tinyxml.h>

#include <cstdlib>
#include <sstream>
#include <strata/data/parse_error.hpp>
#include <vector>

namespace strata::robot::detail {
namespace {

// Beams per scan line at most: far above any real laser, far below an allocation problem.
constexpr double kMaxSamples = 1e6;

const TiXmlElement* child(const TiXmlElement* e, const char* name) {
  return e ? e->FirstChildElement(name) : nullptr;
}

// Reads the number in element `e` (when present) into `out`.
void read_number(const TiXmlElement* e, double& out, const std::string& what,
                 const std::string& file) {
  if (!e) return;
  const char* text = e->GetText();
  char* end = nullptr;
  const double v = text ? std::strtod(text, &end) : 0.0;
  if (!text || end == text) {
    throw data::ParseError::at_line(file, static_cast<std::size_t>(e->Row()),
                                    "ray sensor " + what + " is not a number");
  }
  while (end && (*end == ' ' || *end == '\n' || *end == '\t' || *end == '\r')) ++end;
  if (end && *end != '\0') {
    throw data::ParseError::at_line(file, static_cast<std::size_t>(e->Row()),
                                    "ray sensor " + what + " is not a number");
  }
  out = v;
}

Eigen::Isometry3d read_pose(const TiXmlElement* e, const std::string& file) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (!e || !e->GetText()) return T;
  std::istringstream in(e->GetText());
  double v[6];
  for (double& x : v) {
    if (!(in >> x)) {
      throw data::ParseError::at_line(file, static_cast<std::size_t>(e->Row()),
                                      "ray sensor <pose> needs six numbers: x y z roll pitch yaw");
    }
  }
  // SDF pose: translation, then fixed-axis roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  T.linear() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

}  // namespace

LaserSpec parse_gazebo_ray_sensor(const TiXmlElement& robot, const std::string& file) {
  const TiXmlElement* found = nullptr;
  std::string reference;
  int count = 0;
  for (const TiXmlElement* g = robot.FirstChildElement("gazebo"); g;
       g = g->NextSiblingElement("gazebo")) {
    for (const TiXmlElement* s = g->FirstChildElement("sensor"); s;
         s = s->NextSiblingElement("sensor")) {
      const char* type = s->Attribute("type");
      if (!type || (std::string(type) != "ray" && std::string(type) != "gpu_ray")) continue;
      const char* ref = g->Attribute("reference");
      if (!ref || !*ref) {
        throw data::ParseError::at_line(file, static_cast<std::size_t>(g->Row()),
                                        "<gazebo> block with a ray sensor has no reference link");
      }
      found = s;
      reference = ref;
      ++count;
    }
  }
  if (count == 0) {
    throw data::ParseError::in_file(
        file, "no laser: no <gazebo reference=\"LINK\"><sensor type=\"ray\"> block");
  }
  if (count > 1) {
    throw data::ParseError::in_file(file,
                                    "more than one ray sensor; the robot needs exactly one laser");
  }
  LaserSpec spec;
  spec.link = reference;
  if (const char* n = found->Attribute("name")) spec.name = n;
  read_number(child(found, "update_rate"), spec.update_rate, "update_rate", file);
  spec.T_link_sensor = read_pose(child(found, "pose"), file);
  const TiXmlElement* ray = child(found, "ray");
  if (!ray) {
    throw data::ParseError::at_line(file, static_cast<std::size_t>(found->Row()),
                                    "ray sensor has no <ray> element");
  }
  const TiXmlElement* horizontal = child(child(ray, "scan"), "horizontal");
  if (!horizontal) {
    throw data::ParseError::at_line(file, static_cast<std::size_t>(ray->Row()),
                                    "ray sensor has no <scan><horizontal> element");
  }
  double samples = spec.samples;
  read_number(child(horizontal, "samples"), samples, "samples", file);
  // Range first: converting a double outside int's range (1e308, nan) to int is undefined.
  if (!(samples >= 1.0 && samples <= kMaxSamples)) {
    throw data::ParseError::at_line(file, static_cast<std::size_t>(horizontal->Row()),
                                    "ray sensor samples must be in [1, " +
                                        std::to_string(static_cast<int>(kMaxSamples)) + "], got " +
                                        std::to_string(samples));
  }
  spec.samples = static_cast<int>(samples);
  read_number(child(horizontal, "min_angle"), spec.min_angle, "min_angle", file);
  read_number(child(horizontal, "max_angle"), spec.max_angle, "max_angle", file);
  if (const TiXmlElement* vertical = child(child(ray, "scan"), "vertical")) {
    double vs = 1;
    read_number(child(vertical, "samples"), vs, "vertical samples", file);
    if (vs > 1) {
      throw data::ParseError::at_line(
          file, static_cast<std::size_t>(vertical->Row()),
          "multi-line ray sensors are not supported (vertical samples > 1)");
    }
  }
  const TiXmlElement* range = child(ray, "range");
  read_number(child(range, "min"), spec.min_range, "range min", file);
  read_number(child(range, "max"), spec.max_range, "range max", file);
  if (const TiXmlElement* noise = child(ray, "noise")) {
    const TiXmlElement* type = child(noise, "type");
    if (type && type->GetText() && std::string(type->GetText()) != "gaussian") {
      throw data::ParseError::at_line(file, static_cast<std::size_t>(type->Row()),
                                      std::string("ray sensor noise type '") + type->GetText() +
                                          "' is not supported (only gaussian)");
    }
    read_number(child(noise, "mean"), spec.noise_mean, "noise mean", file);
    read_number(child(noise, "stddev"), spec.noise_stddev, "noise stddev", file);
  } else {
    spec.noise_stddev = 0.0;
  }
  const std::string err = validate(spec);
  if (!err.empty())
    throw data::ParseError::at_line(file, static_cast<std::size_t>(found->Row()), err);
  return spec;
}

}  // namespace strata::robot::detail
