#pragma once
// Internal: the state of a RosRobot (its subscriptions, the latest messages, tf) and the waits
// and commands its driving and its scans share (ros_robot.cpp, ros_robot_scan.cpp).

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <strata/robot/scan_pattern.hpp>
#include <strata/ros/conversions.hpp>
#include <strata/ros/ros_robot.hpp>
#include <strata/ros/scan_messages.hpp>
#include <thread>

namespace strata::ros {

namespace detail {

/// The angle in (-pi, pi].
inline double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
/// Heading of a pose about z.
inline double yaw_of(const Eigen::Isometry3d& T) {
  return std::atan2(T.linear()(1, 0), T.linear()(0, 0));
}

}  // namespace detail

struct RosRobot::Impl {
  robot::RobotModel model;
  RosRobotParams params;
  std::string base_frame;
  ::ros::NodeHandle nh;
  ::ros::CallbackQueue queue;
  ::ros::AsyncSpinner spinner;
  tf2_ros::Buffer tf;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener;
  ::ros::Publisher cmd_vel, joint_command;
  ::ros::Subscriber odom_sub, joints_sub, scan_sub, cloud_sub, events_sub;

  mutable std::mutex mutex;
  std::condition_variable changed;
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  ::ros::Time odom_stamp;
  std::uint64_t odom_count = 0;
  double pan = NAN, tilt = NAN;
  ::ros::Time joints_stamp;
  std::uint64_t joints_count = 0;
  std::deque<sensor_msgs::LaserScan::ConstPtr> lines;
  bool collecting = false;  // a sweep is under way: keep the lines
  ::ros::Time rested;       // when the last segment ended (0: none yet)
  sensor_msgs::PointCloud2::ConstPtr cloud;
  std::string event;
  std::uint64_t event_count = 0;
  std::string callback_error;  // a malformed message, reported by the next wait
  ::ros::Time tf_odom_stamp;   // the last tf odom -> base a segment used (odometry by tf)
  const std::function<bool()>* interrupt = nullptr;  // RosRobot::interrupt_requested

  void check_interrupt(const std::string& what) const {
    if (interrupt && *interrupt && (*interrupt)()) {
      throw RobotInterrupted("interrupted while waiting for " + what);
    }
  }

  Impl(::ros::NodeHandle& parent, robot::RobotModel m, const RosRobotParams& p)
      : model(std::move(m)),
        params(p),
        base_frame(p.frames.base.empty() ? model.base_link() : p.frames.base),
        nh(parent),
        spinner(1, &queue),
        tf(::ros::Duration(60.0)) {
    nh.setCallbackQueue(&queue);
  }

  std::chrono::steady_clock::time_point deadline() const {
    return std::chrono::steady_clock::now() +
           std::chrono::milliseconds(static_cast<long>(params.message_timeout * 1000.0));
  }

  /// Waits until `ready()` (called with the mutex held) or the timeout; then throws naming `what`.
  template <class Ready>
  void wait(std::unique_lock<std::mutex>& lock, Ready ready, const std::string& what) {
    const auto until = deadline();
    while (!ready()) {
      if (!callback_error.empty()) throw std::runtime_error(callback_error);
      if (!::ros::ok()) throw std::runtime_error("ROS shut down while waiting for " + what);
      check_interrupt(what);
      // Woken by every message; the 0.1 s bound keeps an interrupt from waiting for the timeout.
      const auto step =
          std::min(until, std::chrono::steady_clock::now() + std::chrono::milliseconds(100));
      if (changed.wait_until(lock, step) == std::cv_status::timeout && !ready() &&
          std::chrono::steady_clock::now() >= until) {
        std::ostringstream s;
        s << "timed out after " << params.message_timeout << " s waiting for " << what;
        throw std::runtime_error(s.str());
      }
    }
  }

  /// Polls `ready()` every `period` until it holds or message_timeout passes, then throws
  /// naming `what()` (for what no callback announces: tf, subscribers).
  template <class Ready, class What>
  void poll(Ready ready, What what, std::chrono::milliseconds period) {
    const auto until = deadline();
    while (!ready()) {
      if (!::ros::ok()) throw std::runtime_error("ROS shut down while waiting for " + what());
      check_interrupt(what());
      if (std::chrono::steady_clock::now() > until) {
        std::ostringstream s;
        s << "timed out after " << params.message_timeout << " s waiting for " << what();
        throw std::runtime_error(s.str());
      }
      std::this_thread::sleep_for(period);
    }
  }

  void on_odom(const nav_msgs::Odometry::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    try {
      T_odom_base = from_pose_msg(msg->pose.pose, "odometry");
      odom_stamp = msg->header.stamp;
      ++odom_count;
    } catch (const std::exception& e) {
      callback_error = "topic '" + odom_sub.getTopic() + "': " + e.what();
    }
    changed.notify_all();
  }

  void on_joints(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i) {
      if (msg->name[i] == model.pan_joint().name) pan = msg->position[i];
      if (msg->name[i] == model.tilt_joint().name) tilt = msg->position[i];
    }
    joints_stamp = msg->header.stamp;
    ++joints_count;
    changed.notify_all();
  }

  void on_line(const sensor_msgs::LaserScan::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!collecting) return;  // lines are kept only while a sweep wants them
    lines.push_back(msg);
    changed.notify_all();
  }

  void command_joints(double pan_target, double tilt_target, double tilt_speed) {
    sensor_msgs::JointState cmd;
    cmd.header.stamp = ::ros::Time::now();
    cmd.name = {model.pan_joint().name, model.tilt_joint().name};
    cmd.position = {pan_target, tilt_target};
    if (tilt_speed > 0.0) cmd.velocity = {0.0, tilt_speed};  // 0: the pan's own limit
    joint_command.publish(cmd);
  }

  bool joints_at(double pan_target, double tilt_target) const {
    const double tol = params.joint_tolerance;
    return std::abs(detail::wrap(pan - pan_target)) <= tol && std::abs(tilt - tilt_target) <= tol;
  }

  /// One tilt sweep at `pan_target` from `tilt_from` to `tilt_to` at `tilt_speed` [rad/s]: the
  /// returns of every line measured on the way, by tf at the line's stamp, into `points`.
  void sweep(double pan_target, double tilt_from, double tilt_to, double tilt_speed,
             const Eigen::Isometry3d& T_sensor_base, std::vector<Eigen::Vector3f>& points,
             double& stamp) {
    const std::string joints_what = "the laser joints '" + model.pan_joint().name + "' and '" +
                                    model.tilt_joint().name + "' on '" + joints_sub.getTopic() +
                                    "'";
    command_joints(pan_target, tilt_from, 0.0);
    ::ros::Time start;
    {
      std::unique_lock<std::mutex> lock(mutex);
      // The target is sent again every 0.5 s while the joints are not there: a position target
      // is idempotent, and one lost message must not cost the scan.
      auto resent = std::chrono::steady_clock::now();
      wait(
          lock,
          [&] {
            if (joints_at(pan_target, tilt_from)) return true;
            if (std::chrono::steady_clock::now() - resent > std::chrono::milliseconds(500)) {
              command_joints(pan_target, tilt_from, 0.0);
              resent = std::chrono::steady_clock::now();
            }
            return false;
          },
          joints_what + " at pan " + std::to_string(pan_target) + ", tilt " +
              std::to_string(tilt_from) + " rad");
      start = joints_stamp;
      lines.clear();
      collecting = true;
    }
    // Whatever ends the sweep (its last line, an error), the lines are no longer kept.
    struct StopCollecting {
      Impl& d;
      ~StopCollecting() {
        std::lock_guard<std::mutex> lock(d.mutex);
        d.collecting = false;
        d.lines.clear();
      }
    } stop_collecting{*this};
    command_joints(pan_target, tilt_to, tilt_speed);
    // A joint that stops short of the end (a controller's dead band, a limit) would keep the
    // sweep going for ever while the lines flow: it must arrive within twice the sweep's time
    // plus message_timeout, by the lines' stamps.
    const double sweep_time = tilt_speed > 0.0 ? std::abs(tilt_to - tilt_from) / tilt_speed : 0.0;
    const ::ros::Time give_up = start + ::ros::Duration(2.0 * sweep_time + params.message_timeout);
    std::optional<::ros::Time> arrived;  // when the joints reached the sweep's end
    bool done = false;
    std::vector<sensor_msgs::LaserScan::ConstPtr> batch;
    while (!done) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        wait(
            lock, [&] { return !lines.empty(); },
            "a laser line on '" + scan_sub.getTopic() + "' while " + joints_what +
                " sweep to tilt " + std::to_string(tilt_to) + " rad");
        batch.assign(lines.begin(), lines.end());
        lines.clear();
        if (!arrived && joints_at(pan_target, tilt_to)) arrived = joints_stamp;
      }
      for (const auto& line : batch) {
        if (line->header.stamp <= start) continue;  // measured before the sweep began
        if (!arrived && line->header.stamp > give_up) {
          throw std::runtime_error(joints_what + " did not reach tilt " + std::to_string(tilt_to) +
                                   " rad within " + std::to_string((give_up - start).toSec()) +
                                   " s of robot time (tilt now " + std::to_string(tilt) + ")");
        }
        const Eigen::Isometry3d T_base_laser =
            lookup(base_frame, line->header.frame_id, line->header.stamp);
        append_line_points(*line, (T_sensor_base * T_base_laser).cast<float>(),
                           model.laser().min_range, model.laser().max_range, points);
        stamp = line->header.stamp.toSec();
        if (arrived && line->header.stamp >= *arrived) done = true;  // the last tilt's line
      }
    }
  }

  void on_cloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    cloud = msg;
    changed.notify_all();
  }

  void on_event(const std_msgs::String::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    event = msg->data;
    ++event_count;
    changed.notify_all();
  }

  /// T_odom_base now: the last odometry message, or tf.
  Eigen::Isometry3d odometry_now() {
    if (params.odometry_from_topic) {
      std::lock_guard<std::mutex> lock(mutex);
      return T_odom_base;
    }
    return lookup(params.frames.odom, base_frame, ::ros::Time(0));
  }

  /// T_target_source at `stamp` (0: the latest), waiting up to message_timeout for it.
  Eigen::Isometry3d lookup(const std::string& target, const std::string& source,
                           const ::ros::Time& stamp) {
    std::string error;
    poll([&] { return tf.canTransform(target, source, stamp, &error); },
         [&] {
           return "tf '" + target + "' -> '" + source + "'" + (error.empty() ? "" : ": ") + error;
         },
         std::chrono::milliseconds(2));
    return from_transform_msg(tf.lookupTransform(target, source, stamp).transform, "tf");
  }

  void command(double v, double w) {
    geometry_msgs::Twist t;
    t.linear.x = v;
    t.angular.z = w;
    cmd_vel.publish(t);
  }

  /// Waits for the next odometry after `seen`; returns its count.
  std::uint64_t next_odometry(std::uint64_t seen) {
    if (!params.odometry_from_topic) {
      // The next tf odom -> base, newer than the last one used: the latest stays in the buffer
      // when the robot stops sending, and driving on it would be driving blind.
      const std::string what = "a newer tf '" + params.frames.odom + "' -> '" + base_frame + "'";
      poll(
          [&] {
            ::ros::Time latest;
            try {
              latest =
                  tf.lookupTransform(params.frames.odom, base_frame, ::ros::Time(0)).header.stamp;
            } catch (const tf2::TransformException&) {
            }
            if (latest <= tf_odom_stamp) return false;
            tf_odom_stamp = latest;
            return true;
          },
          [&] { return what; }, std::chrono::milliseconds(2));
      return seen + 1;
    }
    std::unique_lock<std::mutex> lock(mutex);
    wait(
        lock, [&] { return odom_count > seen; }, "odometry on '" + odom_sub.getTopic() + "'");
    return odom_count;
  }
};

}  // namespace strata::ros
