// Loading a RobotModel: urdfdom for the URDF proper, TinyXML (which urdfdom itself uses) for the
// Gazebo sensor block that urdfdom skips and for line-numbered syntax errors.

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <sstream>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/xml_depth.hpp>
#include <strata/robot/robot_model.hpp>

#include "gazebo_sensor.hpp"
#include "urdf_values.hpp"

namespace strata::robot {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

JointType to_type(int t) {
  switch (t) {
    case urdf::Joint::REVOLUTE:
      return JointType::revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::prismatic;
    case urdf::Joint::FLOATING:
      return JointType::floating;
    case urdf::Joint::PLANAR:
      return JointType::planar;
    default:
      return JointType::fixed;
  }
}

CollisionShape to_shape(const urdf::Collision& c, const std::string& link,
                        const std::string& file) {
  CollisionShape s;
  s.T_link_shape = to_isometry(c.origin);
  if (!c.geometry)
    throw data::ParseError::in_file(file, "link '" + link + "': collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.type = CollisionShape::Type::box;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.type = CollisionShape::Type::cylinder;
      s.size = Eigen::Vector3d(cy.radius, cy.radius, cy.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sp = static_cast<const urdf::Sphere&>(*c.geometry);
      s.type = CollisionShape::Type::sphere;
      s.size = Eigen::Vector3d::Constant(sp.radius);
      break;
    }
    default:
      throw data::ParseError::in_file(file, "link '" + link +
                                                "': collision mesh is not supported (footprint and "
                                                "height need box, cylinder or sphere collisions)");
  }
  return s;
}

const char* link_of(const TiXmlElement& joint, const char* which) {
  const TiXmlElement* e = joint.FirstChildElement(which);
  return e ? e->Attribute("link") : nullptr;
}

// urdfdom links each parent to its children with owning pointers before it looks for the root, so
// joints that close a loop (a link its own ancestor) leak the whole loop when it then rejects the
// file. Such joints are found here first, the way urdfdom reads them (the first <parent> and
// <child> of each <joint>), and named.
void check_no_joint_loop(const TiXmlElement& robot, const std::string& file) {
  std::map<std::string, std::vector<std::pair<std::string, const TiXmlElement*>>> children;
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* parent = link_of(*j, "parent");
    const char* child = link_of(*j, "child");
    if (parent && child) children[parent].emplace_back(child, j);
  }
  // Depth-first over the parent -> child graph, with an explicit stack (a chain of many joints
  // must not exhaust the call stack); a link met again while still open is a loop.
  enum class Mark { open, done };
  std::map<std::string, Mark> mark;
  for (const auto& root : children) {
    if (mark.count(root.first)) continue;
    std::vector<std::pair<std::string, std::size_t>> stack{{root.first, 0}};  // link, next child
    mark[root.first] = Mark::open;
    while (!stack.empty()) {
      const auto it = children.find(stack.back().first);
      const std::size_t k = stack.back().second++;
      if (it == children.end() || k >= it->second.size()) {
        mark[stack.back().first] = Mark::done;
        stack.pop_back();
        continue;
      }
      const auto& [child, joint] = it->second[k];
      const auto seen = mark.find(child);
      if (seen == mark.end()) {
        mark[child] = Mark::open;
        stack.emplace_back(child, 0);
      } else if (seen->second == Mark::open) {
        const char* name = joint->Attribute("name");
        throw data::ParseError::at_line(file, static_cast<std::size_t>(joint->Row()),
                                        std::string("joint '") + (name ? name : "") +
                                            "' closes a loop: link '" + child +
                                            "' would be its own ancestor");
      }
    }
  }
}

// urdfdom reports through console_bridge; keep it quiet while parsing, our error says it all.
struct QuietConsole {
  console_bridge::LogLevel saved = console_bridge::getLogLevel();
  QuietConsole() { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); }
  ~QuietConsole() { console_bridge::setLogLevel(saved); }
};

}  // namespace

RobotModel parse_robot_model(const std::string& xml, const std::string& name) {
  data::check_xml_depth(xml, name);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw data::ParseError::at_line(name, static_cast<std::size_t>(std::max(1, doc.ErrorRow())),
                                    std::string("malformed XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") {
    throw data::ParseError::in_file(name, "not a URDF: the root element is not <robot>");
  }
  LaserSpec laser = detail::parse_gazebo_ray_sensor(*robot, name);
  check_no_joint_loop(*robot, name);
  detail::check_urdf_values(*robot, name);

  urdf::ModelInterfaceSharedPtr urdf_model;
  {
    QuietConsole quiet;
    urdf_model = urdf::parseURDF(xml);
  }
  if (!urdf_model) {
    throw data::ParseError::in_file(name, "urdfdom rejected the URDF (run check_urdf for details)");
  }
  std::vector<Link> links;
  std::vector<Joint> joints;
  for (const auto& [link_name, l] : urdf_model->links_) {
    Link link;
    link.name = link_name;
    if (l->parent_joint) link.parent_joint = l->parent_joint->name;
    for (const auto& c : l->collision_array) {
      if (c) link.collisions.push_back(to_shape(*c, link_name, name));
    }
    links.push_back(std::move(link));
  }
  for (const auto& [joint_name, j] : urdf_model->joints_) {
    Joint joint;
    joint.name = joint_name;
    joint.type = to_type(j->type);
    joint.parent_link = j->parent_link_name;
    joint.child_link = j->child_link_name;
    joint.T_parent_joint = to_isometry(j->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (joint.movable() && axis.norm() < 1e-9) {
      throw data::ParseError::in_file(name, "joint '" + joint_name + "' has a zero axis");
    }
    joint.axis = joint.movable() ? axis.normalized() : Eigen::Vector3d::UnitX();
    if (joint.type == JointType::continuous) {
      joint.lower = -INFINITY;
      joint.upper = INFINITY;
    } else if (j->limits) {
      joint.lower = j->limits->lower;
      joint.upper = j->limits->upper;
    }
    if (j->limits) joint.velocity = j->limits->velocity;
    joints.push_back(std::move(joint));
  }
  if (!urdf_model->getLink(laser.link)) {
    throw data::ParseError::in_file(
        name, "the ray sensor's reference '" + laser.link + "' is not a link of the URDF");
  }
  try {
    return RobotModel(urdf_model->getName(), std::move(links), std::move(joints), std::move(laser));
  } catch (const std::invalid_argument& e) {
    throw data::ParseError::in_file(name, e.what());
  }
}

RobotModel load_robot_model(const std::string& path) {
  return parse_robot_model(data::read_file(path), path);
}

}  // namespace strata::robot
