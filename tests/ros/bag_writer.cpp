#include "bag_writer.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <strata/mapping/map_file.hpp>
#include <strata/ros/conversions.hpp>

namespace strata::test {
namespace {

geometry_msgs::TransformStamped stamped(const Eigen::Isometry3d& T, double t,
                                        const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = ::ros::Time(t);
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform = ros::to_transform_msg(T);
  return m;
}

void write_tf(rosbag::Bag& bag, const geometry_msgs::TransformStamped& t, bool is_static) {
  tf2_msgs::TFMessage msg;
  msg.transforms.push_back(t);
  // A static transform's stamp may be anything; the bag's record time must be valid.
  const ::ros::Time record = t.header.stamp.isZero() ? ::ros::Time(1e-3) : t.header.stamp;
  bag.write(is_static ? "/tf_static" : "/tf", record, msg);
}

sensor_msgs::PointCloud2 cloud_of(const std::vector<Eigen::Vector3f>& points, double t,
                                  const CloudBagOptions& o) {
  std::vector<Eigen::Vector3f> pts = points;
  if (o.padded) pts.insert(pts.begin() + pts.size() / 2, Eigen::Vector3f(NAN, 1.0f, 2.0f));
  sensor_msgs::PointCloud2 c;
  c.header.stamp = ::ros::Time(t);
  c.header.frame_id = "scan_sensor";
  c.point_step = o.padded ? 16 : 12;
  for (std::uint32_t k = 0; k < 3; ++k) {
    sensor_msgs::PointField f;
    f.name = std::string(1, char('x' + k));
    f.offset = 4 * k;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  // Organised: two rows of width ceil(n / 2); the odd one out is a NaN point.
  const std::size_t n = pts.size();
  c.height = o.organised ? 2 : 1;
  c.width = static_cast<std::uint32_t>(o.organised ? (n + 1) / 2 : n);
  c.row_step = c.width * c.point_step + (o.organised ? 8 : 0);
  c.data.assign(std::size_t(c.row_step) * c.height, 0);
  for (std::size_t i = 0; i < std::size_t(c.width) * c.height; ++i) {
    const Eigen::Vector3f p = i < n ? pts[i] : Eigen::Vector3f(NAN, NAN, NAN);
    std::uint8_t* at = c.data.data() + (i / c.width) * c.row_step + (i % c.width) * c.point_step;
    std::memcpy(at, p.data(), 12);
  }
  c.is_dense = false;
  return c;
}

}  // namespace

void write_cloud_bag(const data::ScanLog& log, const std::string& bag_file,
                     const CloudBagOptions& o) {
  rosbag::Bag bag(bag_file, rosbag::bagmode::Write);
  const bool fixed_sensor = log.sensor.T_base_sensor.size() == 1;
  if (o.sensor_tf && fixed_sensor) {
    write_tf(bag, stamped(log.T_base_sensor(0), 0.0, "base_link", "scan_sensor"), true);
  }
  if (log.sensor.base_height) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation().z() = -*log.sensor.base_height;  // a child: base_link's parent is odom
    write_tf(bag, stamped(T, 0.0, "base_link", "base_footprint"), true);
  }
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    const double t = log.odometry.poses[i].stamp;
    const Eigen::Isometry3d T_odom_base = log.odometry.poses[i].T_world_body();
    const bool posed = i < o.posed_scans;
    if (o.odom_tf && posed) write_tf(bag, stamped(T_odom_base, t, "odom", "base_link"), false);
    if (o.sensor_tf && !fixed_sensor) {
      write_tf(bag, stamped(log.T_base_sensor(i), t, "base_link", "scan_sensor"), false);
    }
    if (o.odometry && posed) {
      nav_msgs::Odometry odom;
      odom.header.stamp = ::ros::Time(t);
      odom.header.frame_id = "odom";
      odom.child_frame_id = "base_link";
      odom.pose.pose = ros::to_pose_msg(T_odom_base);
      bag.write("/odom", ::ros::Time(t), odom);
    }
    bag.write(o.cloud_topic, ::ros::Time(t), cloud_of(log.scans[i].points, t, o));
  }
}

void write_lines_bag(const std::string& bag_file, const std::vector<TestLine>& lines,
                     const std::vector<std::pair<double, Eigen::Isometry3d>>& odom,
                     const Eigen::Isometry3d& T_base_sensor, const LinesBagOptions& o) {
  rosbag::Bag bag(bag_file, rosbag::bagmode::Write);
  write_tf(bag, stamped(T_base_sensor, 0.0, "base_link", "scan_sensor"), true);
  for (const auto& [t, T] : odom) write_tf(bag, stamped(T, t, "odom", "base_link"), false);
  for (const TestLine& l : lines) {
    write_tf(bag, stamped(l.T_base_laser, l.stamp, "base_link", "laser"), false);
    sensor_msgs::LaserScan s;
    s.header.stamp = ::ros::Time(l.stamp);
    s.header.frame_id = "laser";
    s.angle_min = static_cast<float>(o.angle_min);
    s.angle_increment = static_cast<float>(o.angle_increment);
    s.angle_max = static_cast<float>(o.angle_min + (l.ranges.size() - 1) * o.angle_increment);
    s.range_min = static_cast<float>(o.range_min);
    s.range_max = static_cast<float>(o.range_max);
    s.ranges = l.ranges;
    bag.write("/scan", ::ros::Time(l.stamp), s);
  }
}

double largest_position_difference(const std::vector<Eigen::Isometry3d>& a,
                                   const std::vector<Eigen::Isometry3d>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, (a[i].translation() - b[i].translation()).norm());
  }
  return worst;
}

std::size_t differing_patches(const std::string& a, const std::string& b, float tolerance) {
  const auto heights = [](const std::string& file) {
    std::map<std::pair<int, int>, std::vector<float>> out;
    mapping::load_map(file).for_each_cell([&](mapping::CellIndex c, mapping::PatchRange r) {
      for (const mapping::Patch& p : r) out[{c.x, c.y}].push_back(p.mean);
    });
    return out;
  };
  auto ha = heights(a);
  const auto hb = heights(b);
  std::size_t differ = 0;
  for (const auto& [cell, hs] : hb) {
    const auto it = ha.find(cell);
    if (it == ha.end() || it->second.size() != hs.size()) {
      ++differ;
    } else {
      for (std::size_t k = 0; k < hs.size(); ++k) {
        if (std::abs(hs[k] - it->second[k]) > tolerance) {
          ++differ;
          break;
        }
      }
    }
    if (it != ha.end()) ha.erase(it);
  }
  return differ + ha.size();
}

}  // namespace strata::test
