#include <cmath>
#include <stdexcept>
#include <strata/ros/contract.hpp>
#include <strata/ros/conversions.hpp>
#include <string>

namespace strata::ros {

const char* to_string(ScanMode mode) { return mode == ScanMode::lines ? "lines" : "cloud"; }

ScanMode scan_mode_from_string(const std::string& text) {
  if (text == "lines") return ScanMode::lines;
  if (text == "cloud") return ScanMode::cloud;
  throw std::invalid_argument("scan mode '" + text + "' is neither 'lines' nor 'cloud'");
}

namespace {

template <class Quaternion>
Eigen::Quaterniond checked_rotation(const Quaternion& q, const char* what) {
  const Eigen::Quaterniond r(q.w, q.x, q.y, q.z);
  const double n = r.norm();
  if (!std::isfinite(n) || n < 1e-6) {
    throw std::invalid_argument(
        std::string(what) + ": orientation is not a rotation (|q| = " + std::to_string(n) + ")");
  }
  return r.normalized();
}

template <class Vector>
Eigen::Vector3d checked_translation(const Vector& v, const char* what) {
  const Eigen::Vector3d t(v.x, v.y, v.z);
  if (!t.allFinite()) throw std::invalid_argument(std::string(what) + ": position is not finite");
  return t;
}

}  // namespace

geometry_msgs::Pose to_pose_msg(const Eigen::Isometry3d& T) {
  geometry_msgs::Pose p;
  const Eigen::Quaterniond q(T.linear());
  p.position.x = T.translation().x();
  p.position.y = T.translation().y();
  p.position.z = T.translation().z();
  p.orientation.w = q.w();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  return p;
}

geometry_msgs::Transform to_transform_msg(const Eigen::Isometry3d& T) {
  geometry_msgs::Transform t;
  const Eigen::Quaterniond q(T.linear());
  t.translation.x = T.translation().x();
  t.translation.y = T.translation().y();
  t.translation.z = T.translation().z();
  t.rotation.w = q.w();
  t.rotation.x = q.x();
  t.rotation.y = q.y();
  t.rotation.z = q.z();
  return t;
}

Eigen::Isometry3d from_pose_msg(const geometry_msgs::Pose& pose, const char* what) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = checked_rotation(pose.orientation, what).toRotationMatrix();
  T.translation() = checked_translation(pose.position, what);
  return T;
}

Eigen::Isometry3d from_transform_msg(const geometry_msgs::Transform& t, const char* what) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = checked_rotation(t.rotation, what).toRotationMatrix();
  T.translation() = checked_translation(t.translation, what);
  return T;
}

}  // namespace strata::ros
