#pragma once
// Internal to the bag source: what open_rosbag learns of each scan, and the two scan kinds'
// indexing (at open) and reading (per scan).

#include <ros/time.h>
#include <rosbag/bag.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bag_poses.hpp"

namespace strata::ros::detail {

/// Everything about one scan except its points.
struct BagScan {
  std::string name;  ///< "<topic>@<stamp>"
  ::ros::Time stamp;
  /// Receipt times of the scan's first and last message: the window read() views.
  ::ros::Time record_first, record_last;
  std::size_t ordinal = 0;               ///< Cloud: its place among messages at record_first.
  std::vector<::ros::Time> line_stamps;  ///< Lines: header stamps of the scan's lines, sorted.
  std::string frame;                     ///< The frame its points are in.
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
  std::string error;  ///< Not empty: the scan cannot be posed; read() reports this.
};

/// The bag and what poses its scans.
struct BagContext {
  std::string bag_file;
  std::string topic;  ///< The bag's name of the scan topic.
  std::string base_frame, odom_frame;
  std::unique_ptr<rosbag::Bag> bag;
  std::unique_ptr<BagTf> tf;
  std::unique_ptr<OdometryTrack> odom;  ///< Null: T_odom_base from tf.

  /// T_odom_base at `stamp`; nullopt with `error` set when neither odometry nor tf has it.
  std::optional<Eigen::Isometry3d> odom_base(double stamp, std::string& error) const;
  /// Fills scan.T_odom_base and T_base_sensor (base <- `sensor_frame`) at scan.stamp, or
  /// scan.error.
  void pose(BagScan& scan, const std::string& sensor_frame) const;
};

/// "<topic>@<sec>.<nsec>": unique per scan, exact.
std::string scan_name(const std::string& topic, const ::ros::Time& stamp);

/// One scan per PointCloud2 of ctx.topic, in stamp order.
/// @throws data::ParseError naming the bag and frame when a cloud's frame is not in tf.
std::vector<BagScan> index_clouds(const BagContext& ctx);
std::vector<Eigen::Vector3f> read_cloud(const BagContext& ctx, const BagScan& scan);

/// The LaserScan lines of ctx.topic grouped into scans by the sweep rule (BagSourceOptions),
/// each expressed in `sensor_frame` (empty: the base) at its first line's stamp.
/// @throws data::ParseError naming the bag and frame when the laser's frame is not in tf, or when
///         tf gives the pose of no line.
std::vector<BagScan> index_lines(const BagContext& ctx, const std::string& sensor_frame,
                                 double max_line_gap);
/// The points of the scan's lines in its sensor frame: each line through T_odom_base and
/// T_base_laser at its own stamp, so that motion during a sweep is undone.
std::vector<Eigen::Vector3f> read_lines(const BagContext& ctx, const BagScan& scan);

}  // namespace strata::ros::detail
