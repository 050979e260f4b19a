// RosRobot: the exploration loop's robot::Robot over ROS 1 topics and tf. Its state and shared
// waits are in ros_robot_impl.hpp, its scans in ros_robot_scan.cpp; here the set-up and the
// driving of a path segment.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/ros/ros_robot.hpp>

#include "ros_robot_impl.hpp"

namespace strata::ros {

using detail::wrap;
using detail::yaw_of;

namespace {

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
    r.reason = reason;
    r.detail = std::move(detail);
    r.T_odom_base = d.odometry_now();
    // A segment the robot did not move on (its goal where it stands, or a command the base never
    // acted on) leaves the last cloud current: a base sweeps after it has moved, so a scan that
    // waited for a newer cloud would wait for one that never comes (seen in the cloud-mode
    // system test, once in several CI runs).
    const Eigen::Isometry3d moved = T0.inverse() * r.T_odom_base;
    if (moved.translation().norm() > 1e-4 || Eigen::AngleAxisd(moved.linear()).angle() > 1e-4)
      d.rested = ::ros::Time::now();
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
