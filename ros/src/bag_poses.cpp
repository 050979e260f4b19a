#include "bag_poses.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/view.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <strata/data/parse_error.hpp>
#include <strata/ros/conversions.hpp>

namespace strata::ros::detail {
namespace {

data::ParseError bag_error(const std::string& bag_file, const std::string& reason) {
  return data::ParseError::in_file(bag_file, reason);
}

std::string joined(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string strip_slash(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

std::string require_topic(const std::string& bag_file, rosbag::Bag& bag, const std::string& topic,
                          const std::string& type, const char* flag) {
  rosbag::View all(bag);
  std::vector<std::string> of_type;
  const rosbag::ConnectionInfo* found = nullptr;
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    if (c->datatype == type &&
        std::find(of_type.begin(), of_type.end(), c->topic) == of_type.end()) {
      of_type.push_back(c->topic);
    }
    if (strip_slash(c->topic) == strip_slash(topic) && (!found || c->datatype == type)) found = c;
  }
  std::sort(of_type.begin(), of_type.end());
  if (!found) {
    throw bag_error(bag_file, std::string(flag) + " topic '" + topic + "' is not in the bag (its " +
                                  type + " topics: " + joined(of_type) + ")");
  }
  if (found->datatype != type) {
    throw bag_error(bag_file, std::string(flag) + " topic '" + found->topic + "' holds " +
                                  found->datatype + ", not " + type + " (the bag's " + type +
                                  " topics: " + joined(of_type) + ")");
  }
  if (rosbag::View(bag, rosbag::TopicQuery(found->topic)).size() == 0) {
    throw bag_error(bag_file, std::string(flag) + " topic '" + found->topic + "' has no messages");
  }
  return found->topic;
}

OdometryTrack::OdometryTrack(const std::string& bag_file, rosbag::Bag& bag,
                             const std::string& topic) {
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic))) {
    const nav_msgs::Odometry::ConstPtr odom = m.instantiate<nav_msgs::Odometry>();
    if (!odom) continue;  // require_topic checked the type; another connection's md5 differs
    if (poses_.empty()) child_frame_ = strip_slash(odom->child_frame_id);
    const std::string what =
        bag_file + ": " + topic + " at " + std::to_string(odom->header.stamp.toSec()) + " s";
    try {
      poses_.emplace_back(odom->header.stamp.toSec(), from_pose_msg(odom->pose.pose, what.c_str()));
    } catch (const std::invalid_argument& e) {
      throw data::ParseError(e.what());
    }
  }
  if (poses_.empty()) throw bag_error(bag_file, "odometry topic '" + topic + "' has no messages");
  // Bags are in receipt order; stamps may be out of order by a little.
  std::stable_sort(poses_.begin(), poses_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
}

std::optional<Eigen::Isometry3d> OdometryTrack::at(double stamp) const {
  if (stamp < poses_.front().first || stamp > poses_.back().first) return std::nullopt;
  const auto hi = std::lower_bound(poses_.begin(), poses_.end(), stamp,
                                   [](const auto& p, double t) { return p.first < t; });
  if (hi->first == stamp || hi == poses_.begin()) return hi->second;
  const auto lo = hi - 1;
  const double s = (stamp - lo->first) / (hi->first - lo->first);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1.0 - s) * lo->second.translation() + s * hi->second.translation();
  T.linear() = Eigen::Quaterniond(lo->second.linear())
                   .slerp(s, Eigen::Quaterniond(hi->second.linear()))
                   .toRotationMatrix();
  return T;
}

BagTf::BagTf(const std::string& bag_file, rosbag::Bag& bag) : bag_file_(bag_file) {
  std::vector<std::string> topics;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    const std::string t = strip_slash(c->topic);
    if ((t == "tf" || t == "tf_static") && c->datatype == "tf2_msgs/TFMessage") {
      topics.push_back(c->topic);
    }
  }
  // The cache must hold the whole bag: the default 10 s would drop all but the end of it.
  const double span = all.size() ? (all.getEndTime() - all.getBeginTime()).toSec() : 0.0;
  tf_ = std::make_unique<tf2::BufferCore>(::ros::Duration(span + 10.0));
  if (topics.empty()) return;
  // tf2 logs every repeated or malformed transform on stderr; such ones are counted instead.
  std::set<std::pair<std::string, std::uint64_t>> seen;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics))) {
    const tf2_msgs::TFMessage::ConstPtr msg = m.instantiate<tf2_msgs::TFMessage>();
    if (!msg) continue;
    const bool is_static = strip_slash(m.getTopic()) == "tf_static";
    for (geometry_msgs::TransformStamped t : msg->transforms) {
      t.header.frame_id = strip_slash(t.header.frame_id);
      t.child_frame_id = strip_slash(t.child_frame_id);
      const auto& q = t.transform.rotation;
      const auto& p = t.transform.translation;
      const double qn = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
      const bool ok = !t.header.frame_id.empty() && !t.child_frame_id.empty() &&
                      t.header.frame_id != t.child_frame_id && std::isfinite(qn) && qn > 1e-12 &&
                      std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      const std::uint64_t ns = is_static ? 0 : t.header.stamp.toNSec();
      if (!ok || (!is_static && !seen.emplace(t.child_frame_id, ns).second)) {
        ++skipped_;
        continue;
      }
      if (!tf_->setTransform(t, "bag", is_static)) ++skipped_;
    }
  }
}

bool BagTf::has_frame(const std::string& frame) const {
  return tf_->_frameExists(strip_slash(frame));
}

void BagTf::require_frame(const std::string& frame, const std::string& role) const {
  if (has_frame(frame)) return;
  std::vector<std::string> frames;
  tf_->_getFrameStrings(frames);
  std::sort(frames.begin(), frames.end());
  throw bag_error(bag_file_, "frame '" + frame + "' (" + role +
                                 ") is never in the bag's tf (its frames: " + joined(frames) + ")");
}

std::optional<Eigen::Isometry3d> BagTf::lookup(const std::string& target, const std::string& source,
                                               double stamp, std::string& error) const {
  if (strip_slash(target) == strip_slash(source)) return Eigen::Isometry3d::Identity();
  try {
    // Time 0 means "the latest" to tf2; a stamp of 0 is taken as that.
    const geometry_msgs::TransformStamped t =
        tf_->lookupTransform(strip_slash(target), strip_slash(source), ::ros::Time(stamp));
    return from_transform_msg(t.transform, "tf");
  } catch (const std::exception& e) {  // tf2::TransformException, a negative stamp
    error =
        "no tf " + target + " <- " + source + " at " + std::to_string(stamp) + " s: " + e.what();
    std::replace(error.begin(), error.end(), '\n', ' ');
    return std::nullopt;
  }
}

std::optional<Eigen::Isometry3d> BagTf::latest(const std::string& target,
                                               const std::string& source) const {
  std::string ignored;
  return lookup(target, source, 0.0, ignored);
}

}  // namespace strata::ros::detail
