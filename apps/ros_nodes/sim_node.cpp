#include "sim_node.hpp"

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/world.hpp>
#include <thread>

#include "sim_messages.hpp"

namespace strata_sim_node {
namespace {

namespace robot = strata::robot;
namespace sim = strata::sim;

// A pan-tilt unit's joint velocity when the URDF gives none [rad/s].
constexpr double kDefaultJointVelocity = 2.0;

sim::SimRobotParams robot_params(const SimNodeConfig& c) {
  sim::SimRobotParams p;
  p.seed = c.seed;
  p.lidar.seed = c.seed;
  p.lidar.noise = c.noise;
  p.lidar.parallel = false;  // one line per tick: threads would cost more than they save
  if (!c.noise) p.odometry = {0.0, 0.0, 0.0};
  return p;
}

double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

}  // namespace

void SimNode::Joint::step(double dt) {
  const double v =
      commanded_velocity > 0.0 ? std::min(commanded_velocity, max_velocity) : max_velocity;
  const double delta = std::clamp(target - position, -v * dt, v * dt);
  position += delta;
  velocity = delta / dt;
}

SimNode::SimNode(const SimNodeConfig& config, ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : config_(config), world_(sim::load_world(config.world)) {
  robot::RobotModel model = robot::parse_robot_model(
      config.robot_description, config.robot.empty() ? "robot_description" : config.robot);
  try {
    robot_ = std::make_unique<sim::SimulatedRobot>(world_, std::move(model), config.start_x,
                                                   config.start_y, config.start_yaw,
                                                   robot_params(config));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("start pose (~start_x, ~start_y): ") + e.what());
  }
  // The URDF from ~robot becomes robot_description, as a ROS robot's launch file sets it.
  if (!config.robot.empty()) nh.setParam("robot_description", config.robot_description);
  const robot::RobotModel& m = robot_->model();
  frames_.base = m.base_link();
  dt_ = 1.0 / m.laser().update_rate;
  laser_frame_ = m.laser().link;
  sensor_frame_ = laser_frame_;
  // A LaserScan's beams start at its frame's origin: with a sensor pose in the Gazebo block the
  // scan gets a frame of its own, a child of the link.
  if (!m.laser().T_link_sensor.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) {
    sensor_frame_ = laser_frame_ + "_" + m.laser().name;
    T_sensor_link_ = m.laser().T_link_sensor.inverse();
  }
  for (auto [joint, spec] :
       {std::pair{&pan_, &m.pan_joint()}, std::pair{&tilt_, &m.tilt_joint()}}) {
    joint->name = spec->name;
    joint->lower = spec->lower;
    joint->upper = spec->upper;
    joint->max_velocity = spec->velocity > 0.0 ? spec->velocity : kDefaultJointVelocity;
    joint->position = joint->target = std::clamp(0.0, spec->lower, spec->upper);
  }
  if (config.scan_mode == strata::ros::ScanMode::cloud) {
    pattern_lines_ = robot::scan_lines(robot::scan_pattern_for(m.laser()), m);
  }

  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  odom_pub_ = nh.advertise<nav_msgs::Odometry>(topics_.odom, 50);
  truth_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth", 50);
  joints_pub_ = nh.advertise<sensor_msgs::JointState>(topics_.joint_states, 50);
  if (config.scan_mode == strata::ros::ScanMode::lines) {
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>(topics_.scan, 50);
  } else {
    // Latched: a client that subscribes while the robot stands still gets the cloud taken there
    // instead of waiting for a next one that would never come.
    cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>(topics_.cloud, 2, true);
  }
  events_pub_ = pnh.advertise<std_msgs::String>("events", 10);
  cmd_sub_ = nh.subscribe(topics_.cmd_vel, 10, &SimNode::on_cmd_vel, this,
                          ros::TransportHints().tcpNoDelay());
  joint_sub_ = nh.subscribe(topics_.joint_command, 10, &SimNode::on_joint_command, this,
                            ros::TransportHints().tcpNoDelay());

  const Eigen::Isometry3d& T = robot_->true_pose_for_evaluation();
  ROS_INFO(
      "strata_sim_node: robot '%s' at (%.2f, %.2f, %.2f) yaw %.3f in '%s'; %s mode, %g x "
      "real time, %s",
      m.name().c_str(), T.translation().x(), T.translation().y(), T.translation().z(), yaw_of(T),
      config.world.c_str(), strata::ros::to_string(config.scan_mode), config.real_time_factor,
      config.noise ? "with noise" : "no noise");
}

void SimNode::on_cmd_vel(const geometry_msgs::Twist& msg) {
  if (!std::isfinite(msg.linear.x) || !std::isfinite(msg.angular.z)) {
    ROS_WARN_THROTTLE(5.0, "strata_sim_node: cmd_vel with a non-finite velocity ignored");
    return;
  }
  command_ = Command{msg.linear.x, msg.angular.z, robot_->time()};
}

void SimNode::on_joint_command(const sensor_msgs::JointState& msg) {
  if (config_.scan_mode == strata::ros::ScanMode::cloud) {
    ROS_WARN_ONCE(
        "strata_sim_node: joint_command ignored: in cloud mode the robot sweeps its "
        "pan-tilt unit itself");
    return;
  }
  if (msg.position.size() != msg.name.size()) {
    ROS_WARN_THROTTLE(5.0,
                      "strata_sim_node: joint_command with %zu names but %zu positions "
                      "ignored",
                      msg.name.size(), msg.position.size());
    return;
  }
  for (std::size_t i = 0; i < msg.name.size(); ++i) {
    Joint* joint = msg.name[i] == pan_.name ? &pan_ : msg.name[i] == tilt_.name ? &tilt_ : nullptr;
    if (joint == nullptr) {
      if (warned_joints_.insert(msg.name[i]).second) {
        ROS_WARN(
            "strata_sim_node: joint_command names unknown joint '%s' (pan is '%s', tilt "
            "'%s'); ignored",
            msg.name[i].c_str(), pan_.name.c_str(), tilt_.name.c_str());
      }
      continue;
    }
    if (!std::isfinite(msg.position[i])) {
      ROS_WARN_THROTTLE(5.0, "strata_sim_node: joint_command: non-finite position of '%s' ignored",
                        joint->name.c_str());
      continue;
    }
    joint->target = std::clamp(msg.position[i], joint->lower, joint->upper);
    // A velocity with the target (as position-velocity controllers take it) sets the speed of
    // this move, capped at the limit; none, 0 or an invalid one: the limit.
    const double v = i < msg.velocity.size() ? msg.velocity[i] : 0.0;
    joint->commanded_velocity = std::isfinite(v) && v > 0.0 ? v : 0.0;
  }
}

void SimNode::report_stop(const robot::FollowResult& stop) {
  if (blocked_) return;  // pushing on against the same obstacle is no news
  blocked_ = true;
  const Eigen::Vector3d p = robot_->true_pose_for_evaluation().translation();
  char where[96];
  std::snprintf(where, sizeof where, " (world (%.3f, %.3f), t = %.3f s)", p.x(), p.y(),
                robot_->time());
  std_msgs::String line;
  line.data = std::string(robot::to_string(stop.reason)) + ": " + stop.detail + where;
  ROS_ERROR("strata_sim_node: %s", line.data.c_str());
  events_pub_.publish(line);
}

std::vector<float> SimNode::cast_line(double pan, double tilt) {
  sim::LidarParams lp = robot_params(config_).lidar;
  lp.seed = config_.seed * 1000003u + lines_cast_++;  // a noise stream per line
  return sim::simulate_ranges(world_, robot_->model(), {robot::LineCommand{pan, tilt}},
                              robot_->true_pose_for_evaluation(), lp);
}

void SimNode::cloud_tick(bool commanded, double t) {
  if (commanded) {
    if (sweep_) {
      ROS_WARN("strata_sim_node: cloud sweep aborted after %zu of %zu lines: commanded to move",
               sweep_->next, sweep_->lines.size());
      sweep_.reset();
    }
    cloud_due_ = true;
    still_since_ = t;
    return;
  }
  if (!sweep_) {
    // Half a second of standing still after a motion command: the client has stopped and waits
    // for a cloud of where it stands.
    if (!cloud_due_ || t - still_since_ < standstill_before_sweep - 1e-9) return;
    sweep_.emplace(Sweep{pattern_lines_, 0, robot::ScanAssembler(robot_->model())});
  }
  const robot::LineCommand line = sweep_->lines[sweep_->next++];
  pan_.position = pan_.target = line.pan;
  tilt_.position = tilt_.target = line.tilt;
  pan_.velocity = tilt_.velocity = 0.0;
  sweep_->assembler.add_line(line, cast_line(line.pan, line.tilt));
  if (sweep_->next < sweep_->lines.size()) return;
  const Eigen::Isometry3f T_base_sensor = robot_->model().T_base_sensor().cast<float>();
  std::vector<Eigen::Vector3f> points = sweep_->assembler.points();
  for (Eigen::Vector3f& p : points) p = T_base_sensor * p;
  cloud_pub_.publish(cloud_msg(points, t, frames_.base));
  sweep_.reset();
  cloud_due_ = false;
}

void SimNode::tick() {
  double v = 0.0, w = 0.0;
  if (command_ && robot_->time() - command_->received <= config_.cmd_vel_timeout) {
    const sim::SimRobotParams& p = robot_->params();
    v = std::clamp(command_->v, -p.speed, p.speed);
    w = std::clamp(command_->w, -p.turn_rate, p.turn_rate);
  }
  const bool commanded = v != 0.0 || w != 0.0;
  if (const auto stop = robot_->step_velocity(v, w, dt_)) {
    report_stop(*stop);
    v = w = 0.0;
  } else if (commanded) {
    blocked_ = false;
  }
  const double t = robot_->time();

  std::vector<float> ranges;
  if (config_.scan_mode == strata::ros::ScanMode::lines) {
    pan_.step(dt_);
    tilt_.step(dt_);
    ranges = cast_line(pan_.position, tilt_.position);
  } else {
    cloud_tick(commanded, t);
  }
  publish_state(t, v, w);
  if (!ranges.empty()) {
    scan_pub_.publish(laser_scan_msg(robot_->model().laser(), ranges, t, sensor_frame_));
  }
}

void SimNode::publish_state(double t, double v, double w) {
  // The clock first: a subscriber's now() is never behind the stamps it receives.
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(t);
  clock_pub_.publish(clock);

  const Eigen::Isometry3d T_odom_base = robot_->odometry();
  const robot::RobotModel& m = robot_->model();
  std::vector<geometry_msgs::TransformStamped> tfs;
  tfs.push_back(transform_msg(T_odom_base, t, frames_.odom, frames_.base));
  // As robot_state_publisher would from joint_states, straight to the laser's link.
  tfs.push_back(transform_msg(m.T_base_laser(pan_.position, tilt_.position) * T_sensor_link_, t,
                              frames_.base, laser_frame_));
  if (sensor_frame_ != laser_frame_) {
    tfs.push_back(transform_msg(T_sensor_link_.inverse(), t, laser_frame_, sensor_frame_));
  }
  tf_.sendTransform(tfs);
  odom_pub_.publish(odometry_msg(T_odom_base, v, w, t, frames_.odom, frames_.base));
  truth_pub_.publish(
      odometry_msg(robot_->true_pose_for_evaluation(), v, w, t, frames_.world, frames_.base));
  sensor_msgs::JointState joints;
  joints.header.stamp = ros::Time(t);
  joints.name = {pan_.name, tilt_.name};
  joints.position = {pan_.position, tilt_.position};
  joints.velocity = {pan_.velocity, tilt_.velocity};
  joints_pub_.publish(joints);
}

void SimNode::run() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(
      std::chrono::duration<double>(dt_ / config_.real_time_factor));
  auto next = clock::now();
  while (ros::ok()) {
    ros::spinOnce();
    tick();
    next += period;
    const auto now = clock::now();
    // Behind by more than a few ticks (a loaded machine): the simulated clock slows down rather
    // than racing to catch up.
    if (next + 4 * period < now) next = now;
    std::this_thread::sleep_until(next);
  }
}

}  // namespace strata_sim_node
