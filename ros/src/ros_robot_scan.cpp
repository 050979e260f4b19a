// A 3D scan from a RosRobot: the robot's own point clouds (cloud mode), or the laser's lines
// swept by the pan/tilt joints it commands, each placed by tf at its stamp.

#include <sensor_msgs/PointCloud2.h>

#include <mutex>
#include <stdexcept>
#include <strata/robot/scan_pattern.hpp>
#include <strata/ros/ros_robot.hpp>
#include <strata/ros/scan_messages.hpp>

#include "ros_robot_impl.hpp"

namespace strata::ros {

robot::RobotScan RosRobot::take_scan(const data::TiltScanPattern& pattern) {
  Impl& d = *impl_;
  const double t_scan = time();
  d.command(0.0, 0.0);
  robot::RobotScan out;
  out.T_base_sensor = d.model.T_base_sensor();
  const Eigen::Isometry3d T_sensor_base = out.T_base_sensor.inverse();
  std::vector<Eigen::Vector3f> points;
  double stamp = 0.0;

  if (d.params.scan_mode == ScanMode::cloud) {
    // The robot sweeps by itself while it stands; the scan is the first cloud stamped after it
    // came to rest under our commands (before the first segment: any cloud, the latched one of
    // where it stands).
    const ::ros::Time rested = d.rested;
    sensor_msgs::PointCloud2::ConstPtr cloud;
    {
      std::unique_lock<std::mutex> lock(d.mutex);
      d.wait(
          lock, [&] { return d.cloud && d.cloud->header.stamp > rested; },
          "a point cloud on '" + d.cloud_sub.getTopic() + "' stamped after " +
              std::to_string(rested.toSec()) + " s (when the robot stopped)");
      cloud = d.cloud;
    }
    const Eigen::Isometry3d T_base_cloud =
        d.lookup(d.base_frame, cloud->header.frame_id, cloud->header.stamp);
    try {
      points = cloud_points(*cloud, (T_sensor_base * T_base_cloud).cast<float>(),
                            d.model.laser().min_range, d.model.laser().max_range);
    } catch (const std::invalid_argument& e) {
      // A robot error like a missing message, not a caller's mistake.
      throw std::runtime_error("topic '" + d.cloud_sub.getTopic() + "': " + e.what());
    }
    stamp = cloud->header.stamp.toSec();
  } else {
    const std::vector<robot::LineCommand> lines =
        robot::scan_lines(robot::scan_pattern_for(d.model.laser(), pattern), d.model);
    // The lines come pan-major: one tilt sweep per pan angle. Each sweep is driven as a real
    // nodding laser is: to its first tilt at full speed, then on to its last at the speed that
    // gives one line per tilt step, placing every line measured on the way by tf at its stamp.
    const double line_rate = d.model.laser().update_rate;
    std::size_t first = 0;
    while (first < lines.size()) {
      std::size_t last = first;
      while (last + 1 < lines.size() && lines[last + 1].pan == lines[first].pan) ++last;
      const double span = lines[last].tilt - lines[first].tilt;
      const double tilt_speed =
          last > first ? std::abs(span) / static_cast<double>(last - first) * line_rate : 0.0;
      d.sweep(lines[first].pan, lines[first].tilt, lines[last].tilt, tilt_speed, T_sensor_base,
              points, stamp);
      first = last + 1;
    }
  }
  ROS_DEBUG("strata: scan of %zu points took %.2f s of robot time", points.size(), time() - t_scan);
  out.scan.points = std::move(points);
  out.T_odom_base = d.odometry_now();
  out.scan.T_world_sensor = out.T_odom_base * out.T_base_sensor;
  out.scan.stamp = stamp;
  return out;
}

}  // namespace strata::ros
