#pragma once
/// @file A robot described by URDF: links, joints, limits, the pan-tilt laser and its kinematics.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <strata/robot/laser_spec.hpp>
#include <string>
#include <vector>

namespace strata::robot {

enum class JointType { fixed, revolute, continuous, prismatic, floating, planar };

/// Name of a joint type as URDF spells it ("revolute").
const char* to_string(JointType type);

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d T_parent_joint = Eigen::Isometry3d::Identity();  ///< `<origin>`.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();                   ///< Unit, in the joint frame.
  double lower = 0.0;     ///< [rad] or [m]; -inf for continuous joints.
  double upper = 0.0;     ///< [rad] or [m]; +inf for continuous joints.
  double velocity = 0.0;  ///< Velocity limit [rad/s] or [m/s]; 0 when not given.

  bool movable() const { return type != JointType::fixed; }
};

/// A collision primitive of a link. Box: `size` = x, y, z extents; cylinder (axis along z):
/// radius, radius, length; sphere: radius in all three [m].
struct CollisionShape {
  enum class Type { box, cylinder, sphere };
  Type type = Type::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d T_link_shape = Eigen::Isometry3d::Identity();
};

struct Link {
  std::string name;
  std::string parent_joint;  ///< Empty for the root.
  std::vector<CollisionShape> collisions;
};

/// Axis-aligned box in the base frame at the zero joint configuration [m].
struct BodyBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// A wheeled robot with a laser on a pan-tilt unit. The base frame is the URDF's root link.
/// The laser is the link named by the Gazebo ray sensor; pan and tilt are the two movable joints
/// on the chain from the root to it (pan: axis vertical, tilt: axis horizontal, at zero
/// configuration). A value type; const methods are thread-safe.
class RobotModel {
 public:
  /// Builds the model from parsed parts; see load_robot_model for the checks.
  /// @throws std::invalid_argument naming what is missing or inconsistent.
  RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints, LaserSpec laser);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::string& base_link() const { return links_[root_].name; }
  const LaserSpec& laser() const { return laser_; }
  const Joint& pan_joint() const { return joints_[pan_]; }
  const Joint& tilt_joint() const { return joints_[tilt_]; }

  /// The laser's sensor frame in the base frame at pan and tilt angles [rad] (forward kinematics
  /// along the chain, including the sensor block's pose). Angles outside the limits are allowed
  /// here; the scan pattern checks them.
  Eigen::Isometry3d T_base_laser(double pan, double tilt) const;
  /// The frame a 3D scan's points are given in: the laser at pan = tilt = 0.
  Eigen::Isometry3d T_base_sensor() const { return T_base_laser(0.0, 0.0); }

  /// Height of the ground contact in the base frame [m]: the origin of a `base_footprint` link
  /// when there is one, else the lowest collision point (at zero configuration).
  double ground_z() const { return ground_z_; }
  /// Bounding box of all collision geometry in the base frame.
  const BodyBox& body() const { return body_; }
  /// Overall height from the ground contact to the top of the collision geometry [m].
  double height() const { return body_.max.z() - ground_z_; }
  /// Points of the base frame (z = ground_z) that rest on the ground: the centres of the
  /// collision shapes that reach the ground (wheels) when there are three or more, otherwise the
  /// four corners of those shapes' footprint.
  const std::vector<Eigen::Vector3d>& ground_contacts() const { return contacts_; }

 private:
  Eigen::Isometry3d T_base_link_zero(std::size_t link) const;
  std::size_t link_index(const std::string& name, const std::string& where) const;
  std::size_t joint_index(const std::string& name, const std::string& where) const;
  void check_structure(const std::string& where);
  void find_pan_tilt(const std::string& where);
  void compute_geometry(const std::string& where);

  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  LaserSpec laser_;
  std::size_t root_ = 0;
  std::size_t pan_ = 0, tilt_ = 0;
  std::vector<std::size_t> chain_;  // joints from the root to the laser link, in order
  double ground_z_ = 0.0;
  BodyBox body_;
  std::vector<Eigen::Vector3d> contacts_;
};

/// Reads a URDF file with urdfdom plus its Gazebo ray-sensor block.
/// @throws data::ParseError naming the file on malformed XML, a URDF urdfdom rejects, no
/// `<sensor type="ray">` block, a block naming an unknown link, or a chain to the laser without
/// exactly one pan and one tilt joint; std::runtime_error when the file cannot be read.
RobotModel load_robot_model(const std::string& path);

/// As load_robot_model, from the XML text; `name` is used in error messages.
RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& name);

}  // namespace strata::robot
