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

namespace {

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }
bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::string validate(const RosRobotParams& p) {
  if (!positive(p.speed)) return "speed must be positive and finite";
  if (!positive(p.turn_rate)) return "turn_rate must be positive and finite";
  if (!positive(p.heading_gain)) return "heading_gain must be positive and finite";
  if (!positive(p.yaw_tolerance)) return "yaw_tolerance must be positive and finite";
  if (!positive(p.goal_tolerance)) return "goal_tolerance must be positive and finite";
  if (!positive(p.joint_tolerance)) return "joint_tolerance must be positive and finite";
  if (!positive(p.stall_time)) return "stall_time must be positive and finite";
  if (!positive(p.stall_distance)) return "stall_distance must be positive and finite";
  if (!positive(p.stall_angle)) return "stall_angle must be positive and finite";
  if (!positive(p.message_timeout)) return "message_timeout must be positive and finite";
  const RobotTopics& t = p.topics;
  for (const std::string* s : {&t.cmd_vel, &t.joint_command, &t.joint_states}) {
    if (s->empty()) return "the cmd_vel, joint_command and joint_states topics must be named";
  }
  if (p.odometry_from_topic && t.odom.empty()) return "odometry from a topic needs its name";
  if (p.scan_mode == ScanMode::lines && t.scan.empty())
    return "scan mode 'lines' needs a scan topic";
  if (p.scan_mode == ScanMode::cloud && t.cloud.empty())
    return "scan mode 'cloud' needs a cloud topic";
  if (p.frames.odom.empty()) return "the odom frame must be named";
  return {};
}

robot::RobotModel model_from_parameter(::ros::NodeHandle& nh, const std::string& parameter) {
  std::string urdf;
  if (!nh.hasParam(parameter)) {
    throw std::runtime_error("parameter '" + nh.resolveName(parameter) +
                             "' (the robot's URDF) is not set");
  }
  if (!nh.getParam(parameter, urdf)) {
    throw std::runtime_error("parameter '" + nh.resolveName(parameter) + "' is not a string");
  }
  return robot::parse_robot_model(urdf, nh.resolveName(parameter));
}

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
    return std::abs(wrap(pan - pan_target)) <= tol && std::abs(tilt - tilt_target) <= tol;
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

RosRobot::RosRobot(::ros::NodeHandle& nh, robot::RobotModel model, const RosRobotParams& params) {
  if (const std::string problem = validate(params); !problem.empty()) {
    throw std::invalid_argument("ROS robot: " + problem);
  }
  impl_ = std::make_unique<Impl>(nh, std::move(model), params);
  Impl& d = *impl_;
  d.interrupt = &interrupt_requested;
  const RobotTopics& t = params.topics;
  d.cmd_vel = d.nh.advertise<geometry_msgs::Twist>(t.cmd_vel, 1);
  d.joint_command = d.nh.advertise<sensor_msgs::JointState>(t.joint_command, 1);
  if (params.odometry_from_topic) d.odom_sub = d.nh.subscribe(t.odom, 50, &Impl::on_odom, &d);
  d.joints_sub = d.nh.subscribe(t.joint_states, 50, &Impl::on_joints, &d);
  if (params.scan_mode == ScanMode::lines) {
    d.scan_sub = d.nh.subscribe(t.scan, 50, &Impl::on_line, &d);
  } else {
    d.cloud_sub = d.nh.subscribe(t.cloud, 2, &Impl::on_cloud, &d);
  }
  if (!params.events_topic.empty()) {
    d.events_sub = d.nh.subscribe(params.events_topic, 10, &Impl::on_event, &d);
  }
  d.tf_listener = std::make_unique<tf2_ros::TransformListener>(d.tf, d.nh, true);
  d.spinner.start();

  std::unique_lock<std::mutex> lock(d.mutex);
  if (params.odometry_from_topic) {
    d.wait(
        lock, [&] { return d.odom_count > 0; },
        "odometry on '" + d.odom_sub.getTopic() + "' (nav_msgs/Odometry)");
  }
  d.wait(
      lock, [&] { return std::isfinite(d.pan) && std::isfinite(d.tilt); },
      "joint states of '" + d.model.pan_joint().name + "' and '" + d.model.tilt_joint().name +
          "' on '" + d.joints_sub.getTopic() + "'");
  lock.unlock();
  if (!params.odometry_from_topic) d.odometry_now();  // tf odom -> base arrives, or an error
  // A message published before a subscriber has connected is lost: the first command to the
  // joints would be, on a loaded machine. Nobody listening at all is an error naming the topic.
  const std::vector<const ::ros::Publisher*> commands{&d.cmd_vel, &d.joint_command};
  for (const ::ros::Publisher* pub : commands) {
    if (pub == &d.joint_command && params.scan_mode == ScanMode::cloud) continue;
    d.poll([&] { return pub->getNumSubscribers() > 0; },
           [&] { return "the robot to subscribe to '" + pub->getTopic() + "'"; },
           std::chrono::milliseconds(10));
  }
}

RosRobot::~RosRobot() {
  if (!impl_) return;
  if (::ros::ok()) impl_->command(0.0, 0.0);
  impl_->spinner.stop();
}

const robot::RobotModel& RosRobot::model() const { return impl_->model; }
Eigen::Isometry3d RosRobot::odometry() const { return impl_->odometry_now(); }
double RosRobot::time() const { return ::ros::Time::now().toSec(); }
const std::string& RosRobot::base_frame() const { return impl_->base_frame; }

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
      d.wait(lock, [&] { return d.cloud && d.cloud->header.stamp > rested; },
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

robot::FollowResult RosRobot::follow_segment(const Eigen::Vector2d& goal_odom,
                                             robot::Direction direction) {
  Impl& d = *impl_;
  const RosRobotParams& p = d.params;
  const double sign = direction == robot::Direction::forward ? 1.0 : -1.0;
  robot::FollowResult r;
  std::uint64_t seen_event;
  {
    std::lock_guard<std::mutex> lock(d.mutex);
    seen_event = d.event_count;
  }
  const Eigen::Isometry3d T0 = d.odometry_now();
  const Eigen::Vector2d start = T0.translation().head<2>();
  const double length = (goal_odom - start).norm();
  const Eigen::Vector2d along =
      length > 1e-9 ? Eigen::Vector2d((goal_odom - start) / length) : Eigen::Vector2d::UnitX();
  // Facing the goal (forward) or turning the rear to it (backward).
  const double heading = std::atan2(sign * along.y(), sign * along.x());
  Eigen::Vector2d last = start;
  std::uint64_t count = 0;

  // Progress is judged over a window of robot time: a stall is a window with too little of it.
  double window_start = time();
  double window_distance = 0.0, window_turn = 0.0, last_yaw = yaw_of(T0);
  const double time_limit = time() + 3.0 * (length / p.speed + M_PI / p.turn_rate) + 10.0;

  auto finish = [&](robot::StopReason reason, std::string detail) {
    d.command(0.0, 0.0);
    d.rested = ::ros::Time::now();
    r.reason = reason;
    r.detail = std::move(detail);
    r.T_odom_base = d.odometry_now();
    const double done = (r.T_odom_base.translation().head<2>() - start).dot(along);
    r.progress = length > 1e-9 ? std::clamp(done / length, 0.0, 1.0) : 1.0;
    return r;
  };
  auto check = [&](const Eigen::Isometry3d& T) -> std::optional<robot::StopReason> {
    {
      std::lock_guard<std::mutex> lock(d.mutex);
      if (d.event_count > seen_event) {
        const std::string& e = d.event;
        r.detail = e;
        if (e.rfind("fall", 0) == 0) return robot::StopReason::fall;
        if (e.rfind("too_steep", 0) == 0) return robot::StopReason::too_steep;
        return robot::StopReason::collision;
      }
    }
    const Eigen::Vector2d now = T.translation().head<2>();
    r.distance += (now - last).norm();
    window_distance += (now - last).norm();
    window_turn += std::abs(wrap(yaw_of(T) - last_yaw));
    last = now;
    last_yaw = yaw_of(T);
    const double t = time();
    if (t - window_start >= p.stall_time) {
      if (window_distance < p.stall_distance && window_turn < p.stall_angle) {
        std::ostringstream s;
        s << "no progress for " << p.stall_time << " s (stalled against an obstacle?)";
        r.detail = s.str();
        return robot::StopReason::collision;
      }
      window_start = t;
      window_distance = window_turn = 0.0;
    }
    if (t > time_limit) {
      r.detail = "the segment took too long";
      return robot::StopReason::collision;
    }
    return std::nullopt;
  };

  // Turn in place.
  if (length > p.goal_tolerance) {
    while (true) {
      count = d.next_odometry(count);
      const Eigen::Isometry3d T = d.odometry_now();
      if (const auto stop = check(T)) return finish(*stop, r.detail);
      const double err = wrap(heading - yaw_of(T));
      if (std::abs(err) <= p.yaw_tolerance) break;
      const double w = std::clamp(p.heading_gain * err, -p.turn_rate, p.turn_rate);
      const double least = std::min(0.1, p.turn_rate);  // below it a base may not turn at all
      d.command(0.0, std::abs(w) < least ? std::copysign(least, err) : w);
    }
  }
  // Drive, steering towards the goal, slowing down over the last 0.2 m.
  while (true) {
    count = d.next_odometry(count);
    const Eigen::Isometry3d T = d.odometry_now();
    if (const auto stop = check(T)) return finish(*stop, r.detail);
    const Eigen::Vector2d pos = T.translation().head<2>();
    const double remaining = length - (pos - start).dot(along);
    if (remaining <= p.goal_tolerance) break;
    const double v = std::clamp(p.speed * remaining / 0.2, 0.05, p.speed);
    double w = 0.0;
    if ((goal_odom - pos).norm() > 0.1) {
      const Eigen::Vector2d to = sign * (goal_odom - pos);
      w = std::clamp(p.heading_gain * wrap(std::atan2(to.y(), to.x()) - yaw_of(T)), -p.turn_rate,
                     p.turn_rate);
    }
    d.command(sign * v, w);
  }
  return finish(robot::StopReason::reached, "");
}

}  // namespace strata::ros
