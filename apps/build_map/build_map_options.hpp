#pragma once
/// @file What `strata build-map` is asked to do.

#include <optional>
#include <strata/data/scan_source.hpp>
#include <string>
#include <vector>

namespace strata::apps {

/// --rosbag's topics and frames: strata::ros::BagSourceOptions (ros/include/strata/ros/
/// bag_source.hpp) without ROS types, so that build-map compiles without ROS.
struct RosbagSourceFlags {
  std::string cloud_topic;          ///< --cloud-topic; exactly one of it and --scan-topic.
  std::string scan_topic;           ///< --scan-topic
  std::string odom_topic;           ///< --odom-topic; empty: tf odom_frame -> base_frame.
  std::string odom_frame = "odom";  ///< --odom-frame
  std::string base_frame;     ///< --base-frame; empty: the odometry's child frame or base_link.
  std::string sensor_frame;   ///< --sensor-frame (lines); empty: the base.
  double max_line_gap = 1.0;  ///< --max-line-gap [s] (lines)
  std::optional<double> base_height;  ///< --base-height [m]; else tf base_footprint, if any.
  data::SensorLimits sensor;          ///< Bags do not record them; tests set them.
};

struct BuildMapOptions {
  data::SourceFormat format = data::SourceFormat::scan_log;
  std::string source_dir;    ///< --log, --3dtk, --kitti or --pcd folder, or the --rosbag file
  std::string trajectory;    ///< --trajectory (PCD folders)
  RosbagSourceFlags rosbag;  ///< format rosbag
  std::string out;           ///< Output folder.
  std::optional<double> resolution;  ///< --resolution; else the configuration's.
  std::string config;                ///< --config YAML file; empty: none.
  bool no_register = false;
  bool no_loops = false;
  bool force = false;    ///< Replace an earlier run in `out`.
  bool progress = true;  ///< Progress on stderr.
};

/// The files of a run, in the order they are written (summary.json last).
const std::vector<std::string>& build_map_outputs();

}  // namespace strata::apps
