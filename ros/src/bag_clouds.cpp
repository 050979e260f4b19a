#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <strata/data/parse_error.hpp>
#include <strata/ros/cloud_points.hpp>

#include "bag_index.hpp"

namespace strata::ros::detail {

std::string scan_name(const std::string& topic, const ::ros::Time& stamp) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "@%u.%09u", stamp.sec, stamp.nsec);
  return topic + buf;
}

std::optional<Eigen::Isometry3d> BagContext::odom_base(double stamp, std::string& error) const {
  if (!odom) return tf->lookup(odom_frame, base_frame, stamp, error);
  if (auto T = odom->at(stamp)) return T;
  error = "no odometry at " + std::to_string(stamp) + " s (the odometry spans " +
          std::to_string(odom->first_stamp()) + " to " + std::to_string(odom->last_stamp()) + " s)";
  return std::nullopt;
}

void BagContext::pose(BagScan& scan, const std::string& sensor_frame) const {
  const double t = scan.stamp.toSec();
  std::string error;
  const std::optional<Eigen::Isometry3d> T_odom_base = odom_base(t, error);
  const std::optional<Eigen::Isometry3d> T_base_sensor =
      T_odom_base ? tf->lookup(base_frame, sensor_frame, t, error) : std::nullopt;
  if (!T_base_sensor) {
    scan.error = error;
    return;
  }
  scan.T_odom_base = *T_odom_base;
  scan.T_base_sensor = *T_base_sensor;
}

std::vector<BagScan> index_clouds(const BagContext& ctx) {
  std::vector<BagScan> scans;
  std::set<std::string> checked{ctx.base_frame};
  for (const rosbag::MessageInstance& m : rosbag::View(*ctx.bag, rosbag::TopicQuery(ctx.topic))) {
    // Only the header is needed here, but a message is read whole; it goes at once.
    const sensor_msgs::PointCloud2::ConstPtr cloud = m.instantiate<sensor_msgs::PointCloud2>();
    if (!cloud) continue;
    BagScan s;
    s.stamp = cloud->header.stamp;
    s.name = scan_name(ctx.topic, s.stamp);
    s.record_first = s.record_last = m.getTime();
    if (!scans.empty() && scans.back().record_first == s.record_first) {
      s.ordinal = scans.back().ordinal + 1;
    }
    s.frame = strip_slash(cloud->header.frame_id);
    if (s.frame.empty()) {
      s.error = "the cloud has no header.frame_id";
    } else {
      if (checked.insert(s.frame).second) {
        ctx.tf->require_frame(s.frame, "header.frame_id of " + ctx.topic);
        ctx.tf->require_frame(ctx.base_frame, "the base frame");
      }
      ctx.pose(s, s.frame);
    }
    scans.push_back(std::move(s));
  }
  // Receipt order is nearly always stamp order; the pipeline needs the latter.
  std::stable_sort(scans.begin(), scans.end(),
                   [](const BagScan& a, const BagScan& b) { return a.stamp < b.stamp; });
  return scans;
}

std::vector<Eigen::Vector3f> read_cloud(const BagContext& ctx, const BagScan& scan) {
  std::size_t k = 0;
  rosbag::View view(*ctx.bag, rosbag::TopicQuery(ctx.topic), scan.record_first, scan.record_first);
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTime() != scan.record_first || k++ != scan.ordinal) continue;
    const sensor_msgs::PointCloud2::ConstPtr cloud = m.instantiate<sensor_msgs::PointCloud2>();
    if (!cloud) break;
    try {
      return cloud_points(*cloud, "PointCloud2");
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
  }
  throw std::runtime_error("the message is no longer in the bag");
}

}  // namespace strata::ros::detail
