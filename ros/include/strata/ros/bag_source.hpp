#pragma once
/// @file ROS 1 bags as a data::ScanSource (issue 12): `strata build-map --rosbag FILE.bag`.
///
/// Scans come from one topic:
///   cloud_topic  sensor_msgs/PointCloud2: each message is one scan, in its header.frame_id
///                (float32 x, y, z; NaN points are dropped; big-endian clouds are refused).
///   scan_topic   sensor_msgs/LaserScan lines of a tilting laser, assembled into 3D scans through
///                tf (see the sweep rule at BagSourceOptions::max_line_gap).
/// Poses: T_odom_base at a scan's stamp from odom_topic (nav_msgs/Odometry, interpolated), or
/// without it from the tf tree of the bag (/tf and /tf_static); T_base_sensor from tf base ->
/// the scan's frame at its stamp. The index (stamps, poses, message positions) is built at open;
/// read(i) reads that scan's messages only.

#include <memory>
#include <optional>
#include <strata/data/scan_source.hpp>
#include <string>

namespace strata::ros {

struct BagSourceOptions {
  std::string cloud_topic;  ///< Exactly one of cloud_topic and scan_topic.
  std::string scan_topic;
  std::string odom_topic;  ///< Empty: T_odom_base from tf odom_frame -> base_frame.
  std::string odom_frame = "odom";
  std::string base_frame;  ///< Empty: the odometry's child_frame_id, else "base_link".
  /// Lines mode: the frame an assembled scan is expressed in (at its first line's stamp); empty:
  /// the base frame. A fixed frame of the laser's mount keeps ranges measured from the laser.
  std::string sensor_frame;
  /// Lines mode, the sweep rule. Lines are taken in stamp order; a new 3D scan starts at a line
  /// when the gap to the previous line exceeds max_line_gap [s], or when the laser starts a tilt
  /// sweep (the tilt, the pitch of the laser's x axis in the base frame, reverses its direction)
  /// at a pan angle (the yaw of that axis) that the current scan has already swept. A nodding
  /// laser thus gives one scan per nod; the paper's pattern (a tilt sweep at each of four pan
  /// angles) one scan per four sweeps, even when the next scan follows without a pause.
  double max_line_gap = 1.0;
  data::SensorLimits sensor;  ///< Stated in build_map's summary; bags do not record it.
  /// Height of the base origin above the ground [m] (MCL needs it); nullopt: the z of base in
  /// base_footprint when the bag's tf has that frame (REP 120), else unknown.
  std::optional<double> base_height;
};

/// Empty when usable, else one line naming the first bad value.
std::string validate(const BagSourceOptions& options);

/// Opens `bag_file` and builds the index. A scan whose pose tf or the odometry cannot give
/// (a stamp outside their time span) stays in the index and read() reports it, so build-map
/// skips and counts it.
/// @throws data::ParseError, one line naming the bag and the topic or frame: a missing file or
///         one that is not a bag, a topic not in the bag (naming the bag's topics of that type),
///         a topic of another message type, no message on it, a frame tf never mentions, no
///         odometry; std::invalid_argument on invalid options.
std::unique_ptr<data::ScanSource> open_rosbag(const std::string& bag_file,
                                              const BagSourceOptions& options);

}  // namespace strata::ros
