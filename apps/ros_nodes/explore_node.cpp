// strata_explore_node: the exploration loop on a robot over ROS (issue 12). The robot is
// strata::ros::RosRobot on the topics of strata/ros/contract.hpp; the map, the frontiers, the
// candidates, the chosen viewpoint and the planned path are published latched after every scan
// and decision, map -> odom on tf from the localization. Services ~pause, ~resume and ~save_map.
// When the run ends it writes map.mls, map.ply, trajectory.tum and summary.json to ~out.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <set>
#include <strata/exploration/explorer.hpp>
#include <strata/ros/conversions.hpp>
#include <strata/ros/map_messages.hpp>
#include <strata/ros/ros_robot.hpp>

#include "explore/explore_run.hpp"
#include "ros_nodes/explore_node_outputs.hpp"
#include "ros_nodes/node_requests.hpp"
#include "ros_nodes/ros_params.hpp"
#include "run/interrupt.hpp"
#include "run/output_folder.hpp"

namespace strata::apps {
namespace {

template <class T>
T param(::ros::NodeHandle& pnh, const std::string& key, T fallback) {
  pnh.param(key, fallback, fallback);
  return fallback;
}

ros::RosRobotParams robot_params(::ros::NodeHandle& pnh) {
  ros::RosRobotParams p;
  p.scan_mode = ros::scan_mode_from_string(param<std::string>(pnh, "scan_mode", "lines"));
  p.odometry_from_topic = param(pnh, "odometry_from_topic", p.odometry_from_topic);
  p.events_topic = param(pnh, "events_topic", p.events_topic);
  p.speed = param(pnh, "speed", p.speed);
  p.turn_rate = param(pnh, "turn_rate", p.turn_rate);
  p.message_timeout = param(pnh, "message_timeout", p.message_timeout);
  p.stall_time = param(pnh, "stall_time", p.stall_time);
  p.frames.map = param(pnh, "map_frame", p.frames.map);
  p.frames.odom = param(pnh, "odom_frame", p.frames.odom);
  p.frames.base = param(pnh, "base_frame", p.frames.base);
  return p;
}

const std::set<std::string> kNodeKeys{"config",
                                      "strategy",
                                      "alpha",
                                      "seed",
                                      "max_scans",
                                      "out",
                                      "force",
                                      "scan_mode",
                                      "odometry_from_topic",
                                      "events_topic",
                                      "speed",
                                      "turn_rate",
                                      "message_timeout",
                                      "stall_time",
                                      "map_frame",
                                      "odom_frame",
                                      "base_frame",
                                      "exit_when_done"};

struct Publishers {
  ::ros::Publisher map, markers, frontiers, candidates, viewpoint, path;
  std::string frame;
  void advertise(::ros::NodeHandle& pnh) {
    map = pnh.advertise<sensor_msgs::PointCloud2>("map", 1, true);
    markers = pnh.advertise<visualization_msgs::MarkerArray>("map_markers", 1, true);
    frontiers = pnh.advertise<sensor_msgs::PointCloud2>("frontiers", 1, true);
    candidates = pnh.advertise<sensor_msgs::PointCloud2>("candidates", 1, true);
    viewpoint = pnh.advertise<geometry_msgs::PoseStamped>("viewpoint", 1, true);
    path = pnh.advertise<nav_msgs::Path>("path", 1, true);
  }
  template <class M>
  void stamp(M& m) {
    m.header.frame_id = frame;
    m.header.stamp = ::ros::Time::now();
  }
  void publish_map(const exploration::Explorer& e) {
    sensor_msgs::PointCloud2 cloud =
        ros::map_cloud(e.pipeline().map(), &e.pipeline().traversability(), &e.layer());
    stamp(cloud);
    map.publish(cloud);
    visualization_msgs::MarkerArray boxes = ros::map_markers(e.pipeline().map(), &e.layer(), frame);
    for (auto& m : boxes.markers) m.header.stamp = ::ros::Time::now();
    markers.publish(boxes);
  }
  void publish_decision(const exploration::Explorer& e, const exploration::DecisionEvent& d) {
    sensor_msgs::PointCloud2 f =
        ros::frontier_cloud(e.pipeline().map(), d.decision_data->frontiers);
    stamp(f);
    frontiers.publish(f);
    sensor_msgs::PointCloud2 c = ros::candidate_cloud(*d.decision_data);
    stamp(c);
    candidates.publish(c);
    if (d.decision_data->chosen) {
      geometry_msgs::PoseStamped v;
      stamp(v);
      v.pose = ros::to_pose_msg(d.decision_data->T_world_goal);
      viewpoint.publish(v);
    }
    nav_msgs::Path p = ros::path_message(d.plan.waypoints);
    stamp(p);
    for (auto& pose : p.poses) pose.header = p.header;
    path.publish(p);
  }
};

int run_node(int argc, char** argv) {
  ::ros::init(argc, argv, "strata_explore", ::ros::init_options::NoSigintHandler);
  if (!::ros::master::check()) {
    throw std::runtime_error("no ROS master at " + ::ros::master::getURI() +
                             " (start roscore, or set ROS_MASTER_URI)");
  }
  ::ros::NodeHandle nh, pnh("~");
  const InterruptRequest interrupt;  // SIGINT/SIGTERM: finish the step, write, exit non-zero
  // Two threads: a service call waiting for the loop's safe point must not stop the map -> odom
  // timer.
  ::ros::AsyncSpinner spinner(2);
  spinner.start();

  // Everything that can be wrong is found before the robot moves.
  const robot::RobotModel model = ros::model_from_parameter(nh);
  ExploreOptions options;
  options.config = param<std::string>(pnh, "config", "");
  if (pnh.hasParam("strategy")) options.strategy = param<std::string>(pnh, "strategy", "");
  if (pnh.hasParam("alpha")) options.alpha = param(pnh, "alpha", 0.55);
  options.seed = static_cast<std::uint64_t>(param(pnh, "seed", 1));
  if (pnh.hasParam("max_scans")) options.max_scans = param(pnh, "max_scans", 200);
  options.out = param<std::string>(pnh, "out", "out/ros_explore");
  options.force = param(pnh, "force", false);
  config::StackConfig config = explore_config(options, model);
  const config::KeySet given = apply_ros_params(pnh, kNodeKeys, config);
  tie_explore_config(given, config, "the ROS parameters");
  exploration::ExplorerParams params;
  params.exploration = config.exploration;
  params.loop = config.loop;
  params.planner = config.planner;
  params.pipeline = config.pipeline;
  if (const std::string problem = exploration::validate(params); !problem.empty()) {
    throw std::invalid_argument("configuration: " + problem);
  }
  const ros::RosRobotParams rp = robot_params(pnh);
  prepare_output_folder(options.out, explore_node_outputs(), options.force);

  ros::RosRobot robot(nh, model, rp);
  robot.interrupt_requested = [] { return InterruptRequest::requested() || !::ros::ok(); };
  exploration::Explorer explorer(robot, params);
  Publishers pub;
  pub.frame = rp.frames.map;
  pub.advertise(pnh);
  tf2_ros::TransformBroadcaster tf;
  NodeRequests requests(pnh, [&](const std::string& dir) {
    return save_map_now(explorer, dir.empty() ? options.out : dir);
  });
  // map -> odom: from the localization after every scan, re-sent at 10 Hz so tf users see it.
  std::mutex tf_mutex;
  geometry_msgs::TransformStamped map_odom;
  map_odom.header.frame_id = rp.frames.map;
  map_odom.child_frame_id = rp.frames.odom;
  map_odom.transform.rotation.w = 1.0;
  const ::ros::WallTimer tf_timer = nh.createWallTimer(::ros::WallDuration(0.1), [&](const auto&) {
    std::lock_guard<std::mutex> lock(tf_mutex);
    const ::ros::Time now = ::ros::Time::now();
    if (now <= map_odom.header.stamp) return;  // the clock stood still: tf takes no repeats
    map_odom.header.stamp = now;
    tf.sendTransform(map_odom);
  });

  std::vector<double> scan_stamps;
  explorer.on_scan = [&](const exploration::ScanEvent& e) {
    scan_stamps.push_back(e.time);
    {
      std::lock_guard<std::mutex> lock(tf_mutex);
      map_odom.transform = ros::to_transform_msg(explorer.pipeline().T_map_odom());
    }
    pub.publish_map(explorer);
    ROS_INFO("scan %d: distance %.1f m, viewpoints %d, patches %zu", e.scan + 1, e.distance,
             e.viewpoints, explorer.pipeline().map().patch_count());
    if (!e.report->warning.empty()) ROS_WARN("scan %d: %s", e.scan + 1, e.report->warning.c_str());
    requests.serve(explorer);
  };
  explorer.on_decision = [&](const exploration::DecisionEvent& e) {
    pub.publish_decision(explorer, e);
    ROS_INFO("decision %d: %zu candidates, %s, %.2f s", e.decision,
             e.decision_data->candidates.candidates.size(),
             e.decision_data->chosen ? "viewpoint chosen" : "nothing left", e.seconds);
    requests.serve(explorer);
  };
  explorer.stop_requested = [&] {
    requests.serve(explorer);
    return InterruptRequest::requested() || !::ros::ok();
  };

  exploration::ExplorationResult result;
  try {
    result = explorer.run();
  } catch (const std::runtime_error& e) {
    // The robot stopped answering (or Ctrl-C came while waiting for it): what was explored so
    // far is still written.
    result.terminated_reason = "robot error";
    result.detail = e.what();
    result.scans = static_cast<int>(scan_stamps.size());
    ROS_ERROR("strata_explore_node: %s", e.what());
  }
  if (InterruptRequest::requested() || !::ros::ok()) result.terminated_reason = "interrupted";
  pub.publish_map(explorer);
  write_explore_node_outputs(options.out, explorer, result, config, scan_stamps);
  ROS_INFO("exploration ended: %s%s%s; %d scans, %.1f m; outputs in %s",
           result.terminated_reason.c_str(), result.detail.empty() ? "" : ": ",
           result.detail.c_str(), result.scans, result.distance, options.out.c_str());
  const bool failed = result.terminated_reason == "interrupted" ||
                      result.terminated_reason == "robot error" ||
                      result.terminated_reason == "fall" || result.terminated_reason == "collision";
  if (!param(pnh, "exit_when_done", true)) {
    // Keep the latched map and the services up until shut down.
    while (::ros::ok() && !InterruptRequest::requested()) {
      requests.serve(explorer);
      ::ros::WallDuration(0.05).sleep();
    }
  }
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace strata::apps

int main(int argc, char** argv) {
  // Lines reach roslaunch's screen (a pipe) as they are written.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // Without a master every parameter lookup would wait for one forever.
  ::ros::master::setRetryTimeout(::ros::WallDuration(3.0));
  try {
    return strata::apps::run_node(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strata_explore_node: %s\n", e.what());
    return 2;
  }
}
