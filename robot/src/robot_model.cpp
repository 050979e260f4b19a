#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <strata/robot/robot_model.hpp>

namespace strata::robot {
namespace {

// A pan axis is within this angle of vertical, a tilt axis within it of horizontal.
constexpr double kAxisToleranceRad = 10.0 * M_PI / 180.0;

Eigen::Isometry3d joint_motion(const Joint& j, double q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (j.type == JointType::revolute || j.type == JointType::continuous) {
    T.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  } else if (j.type == JointType::prismatic) {
    T.translation() = q * j.axis;
  }
  return T;
}

// Half extents of a shape's axis-aligned bounding box in the frame R is given in (exact for
// boxes, cylinders and spheres).
Eigen::Vector3d half_extents(const CollisionShape& s, const Eigen::Matrix3d& R) {
  switch (s.type) {
    case CollisionShape::Type::box:
      return R.cwiseAbs() * (0.5 * s.size);
    case CollisionShape::Type::sphere:
      return Eigen::Vector3d::Constant(s.size.x());
    case CollisionShape::Type::cylinder: {
      const Eigen::Vector3d a = R.col(2);
      const double r = s.size.x(), h = 0.5 * s.size.z();
      Eigen::Vector3d e;
      for (int i = 0; i < 3; ++i)
        e[i] = std::abs(a[i]) * h + r * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
      return e;
    }
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

const char* to_string(JointType t) {
  switch (t) {
    case JointType::fixed:
      return "fixed";
    case JointType::revolute:
      return "revolute";
    case JointType::continuous:
      return "continuous";
    case JointType::prismatic:
      return "prismatic";
    case JointType::floating:
      return "floating";
    case JointType::planar:
      return "planar";
  }
  return "unknown";
}

RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
                       LaserSpec laser)
    : name_(std::move(name)),
      links_(std::move(links)),
      joints_(std::move(joints)),
      laser_(std::move(laser)) {
  const std::string where = "robot '" + name_ + "': ";
  if (links_.empty()) throw std::invalid_argument(where + "no links");
  const std::string err = validate(laser_);
  if (!err.empty()) throw std::invalid_argument(where + err);
  check_structure(where);
  find_pan_tilt(where);
  compute_geometry(where);
}

std::size_t RobotModel::link_index(const std::string& n, const std::string& where) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == n) return i;
  throw std::invalid_argument(where + "no link named '" + n + "'");
}

std::size_t RobotModel::joint_index(const std::string& n, const std::string& where) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == n) return i;
  throw std::invalid_argument(where + "no joint named '" + n + "'");
}

// Every name resolves, there is one root, and the laser link hangs off it by a chain of joints.
void RobotModel::check_structure(const std::string& where) {
  for (const Joint& j : joints_) {
    link_index(j.parent_link, where);
    link_index(j.child_link, where);
  }
  for (const Link& l : links_)
    if (!l.parent_joint.empty()) joint_index(l.parent_joint, where);
  std::size_t roots = 0;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].parent_joint.empty()) {
      root_ = i;
      ++roots;
    }
  }
  if (roots != 1)
    throw std::invalid_argument(where + "expected one root link, found " + std::to_string(roots));

  // The chain from the laser link up to the root, then reversed.
  const std::size_t laser_link = link_index(laser_.link, where);
  for (std::size_t l = laser_link; !links_[l].parent_joint.empty();) {
    const std::size_t j = joint_index(links_[l].parent_joint, where);
    chain_.push_back(j);
    l = link_index(joints_[j].parent_link, where);
    if (chain_.size() > links_.size()) throw std::invalid_argument(where + "kinematic loop");
  }
  std::reverse(chain_.begin(), chain_.end());
}

// Pan and tilt: the movable joints of the chain, told apart by their axes in the base frame.
void RobotModel::find_pan_tilt(const std::string& where) {
  std::vector<std::size_t> movable;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  int pans = 0, tilts = 0;
  for (std::size_t j : chain_) {
    T = T * joints_[j].T_parent_joint;
    if (!joints_[j].movable()) continue;
    const Joint& jt = joints_[j];
    if (jt.type != JointType::revolute && jt.type != JointType::continuous) {
      throw std::invalid_argument(where + "joint '" + jt.name + "' on the chain to laser link '" +
                                  laser_.link + "' is " + to_string(jt.type) +
                                  "; pan and tilt must be revolute or continuous");
    }
    const Eigen::Vector3d axis = (T.linear() * jt.axis).normalized();
    const double from_vertical = std::acos(std::min(1.0, std::abs(axis.z())));
    if (from_vertical <= kAxisToleranceRad) {
      pan_ = j;
      ++pans;
    } else if (std::abs(M_PI / 2 - from_vertical) <= kAxisToleranceRad) {
      tilt_ = j;
      ++tilts;
    } else
      throw std::invalid_argument(where + "joint '" + jt.name +
                                  "' axis is neither vertical (pan) nor horizontal (tilt)");
    movable.push_back(j);
  }
  if (pans != 1 || tilts != 1 || movable.size() != 2) {
    throw std::invalid_argument(
        where + "the chain to laser link '" + laser_.link + "' has " +
        std::to_string(movable.size()) + " movable joints (" + std::to_string(pans) + " pan, " +
        std::to_string(tilts) +
        " tilt); need exactly one pan (vertical axis) and one tilt (horizontal axis)");
  }
}

// Body box, ground contact and contact points at the zero configuration.
void RobotModel::compute_geometry(const std::string& where) {
  body_.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  body_.max = -body_.min;
  struct Extent {
    Eigen::Vector3d lo, hi, centre;
  };
  std::vector<Extent> extents;
  std::ptrdiff_t footprint_link = -1;
  for (std::size_t l = 0; l < links_.size(); ++l) {
    const Eigen::Isometry3d T_base_link = T_base_link_zero(l);
    if (links_[l].name == "base_footprint") footprint_link = static_cast<std::ptrdiff_t>(l);
    for (const CollisionShape& s : links_[l].collisions) {
      const Eigen::Isometry3d T_bs = T_base_link * s.T_link_shape;
      const Eigen::Vector3d e = half_extents(s, T_bs.linear());
      extents.push_back({T_bs.translation() - e, T_bs.translation() + e, T_bs.translation()});
      body_.min = body_.min.cwiseMin(extents.back().lo);
      body_.max = body_.max.cwiseMax(extents.back().hi);
    }
  }
  if (extents.empty()) throw std::invalid_argument(where + "no collision geometry");
  ground_z_ = footprint_link >= 0
                  ? T_base_link_zero(static_cast<std::size_t>(footprint_link)).translation().z()
                  : body_.min.z();
  if (ground_z_ > body_.min.z() + 1e-6) {
    // A base_footprint above the lowest collision point: trust the geometry.
    ground_z_ = body_.min.z();
  }
  std::vector<Extent> touching;
  for (const Extent& e : extents)
    if (e.lo.z() <= ground_z_ + 0.01) touching.push_back(e);
  if (touching.size() >= 3) {
    for (const Extent& e : touching) contacts_.emplace_back(e.centre.x(), e.centre.y(), ground_z_);
  } else {
    Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    for (const Extent& e : (touching.empty() ? extents : touching)) {
      lo = lo.cwiseMin(e.lo.head<2>());
      hi = hi.cwiseMax(e.hi.head<2>());
    }
    contacts_ = {{lo.x(), lo.y(), ground_z_},
                 {hi.x(), lo.y(), ground_z_},
                 {hi.x(), hi.y(), ground_z_},
                 {lo.x(), hi.y(), ground_z_}};
  }
}

Eigen::Isometry3d RobotModel::T_base_link_zero(std::size_t link) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t l = link; !links_[l].parent_joint.empty();) {
    const auto j = std::find_if(joints_.begin(), joints_.end(),
                                [&](const Joint& jt) { return jt.name == links_[l].parent_joint; });
    T = j->T_parent_joint * T;
    l = static_cast<std::size_t>(
        std::find_if(links_.begin(), links_.end(),
                     [&](const Link& k) { return k.name == j->parent_link; }) -
        links_.begin());
  }
  return T;
}

Eigen::Isometry3d RobotModel::T_base_laser(double pan, double tilt) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t j : chain_) {
    const double q = j == pan_ ? pan : (j == tilt_ ? tilt : 0.0);
    T = T * joints_[j].T_parent_joint * joint_motion(joints_[j], q);
  }
  return T * laser_.T_link_sensor;
}

}  // namespace strata::robot
