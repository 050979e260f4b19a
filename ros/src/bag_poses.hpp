#pragma once
// Internal to the bag source: the bag's topics, and poses from its odometry and tf tree.

#include <rosbag/bag.h>
#include <tf2/buffer_core.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace strata::ros::detail {

/// The name the bag stores for `topic` ("cloud" and "/cloud" are the same topic), checked to
/// hold `type` and at least one message.
/// @throws data::ParseError "<bag>: ..." naming the topic (and the bag's topics of `type` when
///         it is missing, or the type it holds instead).
std::string require_topic(const std::string& bag_file, rosbag::Bag& bag, const std::string& topic,
                          const std::string& type, const char* flag);

/// "a/b" for "/a/b": tf2 frame ids carry no leading slash.
std::string strip_slash(const std::string& frame);

/// T_odom_base along a nav_msgs/Odometry topic, interpolated between messages.
class OdometryTrack {
 public:
  /// Reads every message of `topic` (the bag's own name).
  /// @throws data::ParseError naming the bag and topic on a pose that is not finite.
  OdometryTrack(const std::string& bag_file, rosbag::Bag& bag, const std::string& topic);
  /// The child_frame_id of the first message ("" when it gives none).
  const std::string& child_frame() const { return child_frame_; }
  /// T_odom_base at `stamp` [s]; nullopt outside the first and last message's stamps.
  std::optional<Eigen::Isometry3d> at(double stamp) const;
  double first_stamp() const { return poses_.front().first; }
  double last_stamp() const { return poses_.back().first; }

 private:
  std::string child_frame_;
  std::vector<std::pair<double, Eigen::Isometry3d>> poses_;  ///< Sorted by stamp.
};

/// The bag's tf tree (/tf and /tf_static, every tf2_msgs/TFMessage topic named so) in a
/// BufferCore whose cache spans the whole bag.
class BagTf {
 public:
  BagTf(const std::string& bag_file, rosbag::Bag& bag);
  bool has_frame(const std::string& frame) const;
  /// @throws data::ParseError "<bag>: frame '<frame>' (<role>) is never in the bag's tf (its
  ///         frames: ...)" when tf has no such frame.
  void require_frame(const std::string& frame, const std::string& role) const;
  /// T_target_source at `stamp`; nullopt with `error` set when tf cannot give it.
  std::optional<Eigen::Isometry3d> lookup(const std::string& target, const std::string& source,
                                          double stamp, std::string& error) const;
  /// T_target_source from the static transforms or the latest ones.
  std::optional<Eigen::Isometry3d> latest(const std::string& target,
                                          const std::string& source) const;
  std::size_t skipped() const { return skipped_; }  ///< Malformed or repeated transforms.

 private:
  std::string bag_file_;
  std::unique_ptr<tf2::BufferCore> tf_;
  std::size_t skipped_ = 0;
};

}  // namespace strata::ros::detail
