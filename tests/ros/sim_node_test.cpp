// strata_sim_node (apps/ros) as a child process on a master of the test's own: driving by
// cmd_vel, the joints and the laser, a collision, cloud mode and bad parameters. The node runs at
// 20 x real time without noise, in a world of a floor and one wall.

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <strata/data/atomic_file.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/ros/conversions.hpp>
#include <string>
#include <thread>
#include <vector>

#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "ros/node_process.hpp"
#include "ros/ros_environment.hpp"
#include "test_support.hpp"

namespace {

using strata::ros::test::NodeProcess;

#ifdef STRATA_SIM_NODE
constexpr const char* kSimNode = STRATA_SIM_NODE;
#else
constexpr const char* kSimNode = "";
#endif
constexpr double kDt = 1.0 / 75.0;  // the Pioneer's laser line period: the node's tick
constexpr double kWallX = 2.0;      // the wall's face, world frame [m]

// The suite's master and ROS client (ros_environment.hpp); the nodes under test run on the
// simulator's clock, this client on wall time.
const auto* const kEnvironment = strata::ros::test::RosEnvironment::instance();
struct RosSession {
  std::unique_ptr<ros::NodeHandle> nh;
  RosSession() {
    nh = std::make_unique<ros::NodeHandle>();
    // For the nodes under test, which read it when they start.
    ros::param::set("/use_sim_time", true);
  }
};
RosSession& session() {
  static RosSession s;
  return s;
}

// Every message of a topic, in order of arrival.
template <class M>
struct Inbox {
  std::vector<typename M::ConstPtr> msgs;
  ros::Subscriber sub;
  explicit Inbox(const std::string& topic) {
    sub = session().nh->subscribe<M>(
        topic, 10000,
        boost::function<void(const typename M::ConstPtr&)>(
            [this](const typename M::ConstPtr& m) { msgs.push_back(m); }),
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  }
  bool empty() const { return msgs.empty(); }
  const M& last() const { return *msgs.back(); }
};

double stamp(const nav_msgs::Odometry& m) { return m.header.stamp.toSec(); }

// Spins until `done` or `wall_seconds` have passed; whether it was done.
bool spin_until(const std::function<bool()>& done, double wall_seconds) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(wall_seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    ros::spinOnce();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// Publishes `msg` every 2 ms of wall time until `done`.
template <class M>
bool publish_until(const ros::Publisher& pub, const M& msg, const std::function<bool()>& done,
                   double wall_seconds) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(wall_seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    pub.publish(msg);
    ros::spinOnce();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

geometry_msgs::Twist twist(double v, double w = 0.0) {
  geometry_msgs::Twist t;
  t.linear.x = v;
  t.angular.z = w;
  return t;
}

std::vector<std::string> lines_with(const std::string& text, const std::string& part) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find(part) != std::string::npos) out.push_back(line);
  }
  return out;
}

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(kSimNode).empty()) GTEST_SKIP() << "strata_sim_node is not built";
    session();
    dir_ = strata::test::temp_dir("sim_node");
    // A floor with its top at z = 0 and a wall whose face is at x = 2.
    world_ = strata::test::write_world(
        dir_, "wall.sdf",
        strata::test::aabb_model("floor", -4, -3, -0.2, 4, 3, 0) +
            strata::test::aabb_model("wall", kWallX, -3, 0, kWallX + 0.2, 3, 2));
  }

  // The node in namespace `ns` with the world, the Pioneer (unless `with_robot` is false), no
  // noise, 20 x real time, and `params` on top. The command timeout is 2 s rather than 0.5 s:
  // at 20 x real time 0.5 s are 25 ms of wall time, which a loaded machine may let pass between
  // two of the test's commands.
  std::unique_ptr<NodeProcess> start(const std::string& ns, std::vector<std::string> params,
                                     bool with_world = true, bool with_robot = true) {
    std::vector<std::string> args{"__name:=sim", "__ns:=" + ns, "_noise:=false",
                                  "_real_time_factor:=20", "_cmd_vel_timeout:=2.0"};
    if (with_world) args.push_back("_world:=" + world_);
    if (with_robot) args.push_back("_robot:=" + strata::test::pioneer_urdf());
    args.insert(args.end(), params.begin(), params.end());
    return std::make_unique<NodeProcess>(kSimNode, args, dir_ / (ns.substr(1) + ".log"));
  }

  std::filesystem::path dir_;
  std::string world_;
};

TEST_F(SimNodeTest, DrivesByCmdVelAsOdometryAndGroundTruthSay) {
  Inbox<nav_msgs::Odometry> odom("/drive/odom"), truth("/drive/ground_truth");
  Inbox<rosgraph_msgs::Clock> clock("/clock");
  const auto node = start("/drive", {"_start_x:=-2"});
  ASSERT_TRUE(spin_until([&] { return !odom.empty() && !truth.empty(); }, 30)) << node->log();
  ros::Publisher cmd = session().nh->advertise<geometry_msgs::Twist>("/drive/cmd_vel", 10);
  ASSERT_TRUE(spin_until([&] { return cmd.getNumSubscribers() > 0; }, 10));

  const std::size_t first = odom.msgs.size() - 1;
  const nav_msgs::Odometry odom0 = odom.last(), truth0 = truth.last();
  EXPECT_EQ(odom0.header.frame_id, "odom");
  EXPECT_EQ(odom0.child_frame_id, "base_link");  // the URDF's root link
  EXPECT_EQ(truth0.header.frame_id, "world");
  EXPECT_NEAR(truth0.pose.pose.position.x, -2.0, 1e-9);
  EXPECT_NEAR(truth0.pose.pose.position.z, 0.11, 1e-4);  // on its wheels
  const double t0 = stamp(odom0);
  const auto wall0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(publish_until(
      cmd, twist(0.3), [&] { return stamp(odom.last()) >= t0 + 3.0; }, 30));
  const double wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  ASSERT_TRUE(publish_until(
      cmd, twist(0.0), [&] { return odom.last().twist.twist.linear.x == 0.0; }, 10));
  const double t_stop = stamp(odom.last());
  ASSERT_TRUE(spin_until([&] { return stamp(odom.last()) >= t_stop + 0.2; }, 10));

  // Every tick arrived; those that moved moved at the commanded speed, in one run of ticks.
  int moving = 0;
  double first_moving = -1.0, last_moving = -1.0;
  for (std::size_t i = first + 1; i < odom.msgs.size(); ++i) {
    EXPECT_NEAR(stamp(*odom.msgs[i]) - stamp(*odom.msgs[i - 1]), kDt, 1e-6);
    const double v = odom.msgs[i]->twist.twist.linear.x;
    EXPECT_TRUE(v == 0.0 || v == 0.3) << v;
    if (v == 0.0) continue;
    ++moving;
    if (first_moving < 0.0) first_moving = stamp(*odom.msgs[i]);
    last_moving = stamp(*odom.msgs[i]);
  }
  ASSERT_GT(moving, 0);
  EXPECT_NEAR(last_moving - first_moving, (moving - 1) * kDt, 1e-6);  // no gap
  // The first command takes a few ticks to arrive (0.5 s simulated are 25 ms of wall time);
  // the stop was sent only once odometry had reached t0 + 3 s, so the base moved until then.
  EXPECT_LE(first_moving - t0, 0.5);
  EXPECT_GE(last_moving, t0 + 3.0 - 1e-6);
  EXPECT_LE(moving * kDt, 3.6);
  const geometry_msgs::Point& p = odom.last().pose.pose.position;
  const geometry_msgs::Point& q = truth.last().pose.pose.position;
  EXPECT_NEAR(p.x - odom0.pose.pose.position.x, 0.3 * moving * kDt, 0.005);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  // No noise: ground truth moved as odometry says.
  EXPECT_NEAR(q.x - truth0.pose.pose.position.x, p.x - odom0.pose.pose.position.x, 1e-6);
  EXPECT_NEAR(q.y, 0.0, 1e-9);
  EXPECT_NEAR(stamp(truth.last()), stamp(odom.last()), 1.0);
  // /clock is the simulated time, at 20 x real time (3 s in well under 3 s).
  ASSERT_FALSE(clock.empty());
  EXPECT_GE(clock.last().clock.toSec(), t0 + 3.0);
  EXPECT_LT(wall_seconds, 1.5);

  // One command and no more: the base stops on its own after the timeout, 2 s here.
  const std::size_t before = odom.msgs.size();
  cmd.publish(twist(0.3));
  ASSERT_TRUE(spin_until(
      [&] {
        for (std::size_t i = before; i < odom.msgs.size(); ++i) {
          if (odom.msgs[i]->twist.twist.linear.x != 0.0) return true;
        }
        return false;
      },
      10));
  const double t_cmd = stamp(odom.last());
  ASSERT_TRUE(spin_until([&] { return stamp(odom.last()) >= t_cmd + 3.0; }, 10));
  int after = 0;
  for (std::size_t i = before; i < odom.msgs.size(); ++i) {
    if (odom.msgs[i]->twist.twist.linear.x != 0.0) ++after;
  }
  EXPECT_NEAR(after * kDt, 2.0, 2 * kDt);
  EXPECT_EQ(odom.last().twist.twist.linear.x, 0.0);
}

TEST_F(SimNodeTest, JointsFollowJointCommandAndTheScanSeesTheWallWhereItIs) {
  Inbox<sensor_msgs::JointState> joints("/joints/joint_states");
  Inbox<sensor_msgs::LaserScan> scans("/joints/scan");
  Inbox<nav_msgs::Odometry> truth("/joints/ground_truth");
  Inbox<tf2_msgs::TFMessage> tf("/tf");
  const auto node = start("/joints", {});
  ASSERT_TRUE(spin_until([&] { return !joints.empty() && !truth.empty(); }, 30)) << node->log();
  EXPECT_EQ(joints.last().name, (std::vector<std::string>{"pan_joint", "tilt_joint"}));
  ros::Publisher cmd =
      session().nh->advertise<sensor_msgs::JointState>("/joints/joint_command", 10);
  ASSERT_TRUE(spin_until([&] { return cmd.getNumSubscribers() > 0; }, 10));

  const double pan = 0.2, tilt = -0.3;  // tilt < 0: looking up, at the wall and not the floor
  sensor_msgs::JointState target;
  target.name = {"tilt_joint", "pan_joint", "no_such_joint"};
  target.position = {tilt, pan, 1.0};
  cmd.publish(target);
  cmd.publish(target);
  ASSERT_TRUE(spin_until(
      [&] {
        const sensor_msgs::JointState& j = joints.last();
        return std::abs(j.position[0] - pan) < 1e-9 && std::abs(j.position[1] - tilt) < 1e-9;
      },
      10))
      << node->log();
  // At the URDF's velocity limit, 1.5 rad/s: 0.3 rad take 0.2 s.
  double fastest = 0.0;
  for (const auto& j : joints.msgs) {
    for (double v : j->velocity) fastest = std::max(fastest, std::abs(v));
  }
  EXPECT_NEAR(fastest, 1.5, 1e-6);
  const double t_reached = joints.last().header.stamp.toSec();
  ASSERT_TRUE(spin_until(
      [&] { return !scans.empty() && scans.last().header.stamp.toSec() >= t_reached + kDt; }, 10));
  const sensor_msgs::LaserScan scan = scans.last();
  EXPECT_EQ(scan.header.frame_id, "laser_link");
  ASSERT_EQ(scan.ranges.size(), 181u);
  EXPECT_NEAR(scan.angle_min, -M_PI / 2, 1e-6);
  EXPECT_NEAR(scan.angle_increment, M_PI / 180, 1e-6);
  EXPECT_FLOAT_EQ(scan.range_max, 30.0f);

  // tf base -> laser at the scan's stamp is the URDF's forward kinematics at the joints.
  const strata::robot::RobotModel model = strata::robot::parse_robot_model(
      strata::data::read_file(strata::test::pioneer_urdf()), "pioneer2at.urdf");
  const Eigen::Isometry3d T_base_laser = model.T_base_laser(pan, tilt);
  bool found = false;
  for (auto it = tf.msgs.rbegin(); it != tf.msgs.rend() && !found; ++it) {
    for (const auto& t : (*it)->transforms) {
      if (t.header.frame_id == "base_link" && t.child_frame_id == "laser_link" &&
          t.header.stamp == scan.header.stamp) {
        found = true;
        EXPECT_TRUE(
            strata::ros::from_transform_msg(t.transform, "tf").isApprox(T_base_laser, 1e-9));
      }
    }
  }
  EXPECT_TRUE(found) << "no tf base_link -> laser_link at the scan's stamp";

  // The wall plane x = 2 along each beam that meets it (the robot stands at the start).
  const Eigen::Isometry3d T_world_laser =
      strata::ros::from_pose_msg(truth.last().pose.pose, "truth") * T_base_laser;
  int checked = 0;
  for (int i = 0; i < 181; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    const Eigen::Vector3d d = T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    const Eigen::Vector3d o = T_world_laser.translation();
    if (d.x() < 0.3) continue;
    const double r = (kWallX - o.x()) / d.x();
    const Eigen::Vector3d hit = o + r * d;
    if (hit.z() < 0.05 || hit.z() > 1.95 || std::abs(hit.y()) > 2.9) continue;
    EXPECT_NEAR(scan.ranges[i], r, 0.02) << "beam " << i;
    ++checked;
  }
  EXPECT_GT(checked, 60);
  // Beams pointing backwards find nothing: +inf (REP 117).
  EXPECT_TRUE(std::isinf(scan.ranges[0]) && scan.ranges[0] > 0) << scan.ranges[0];
  // The unknown joint was reported, once.
  EXPECT_EQ(lines_with(node->log(), "no_such_joint").size(), 1u) << node->log();
}

TEST_F(SimNodeTest, DrivingIntoTheWallIsOneCollisionEventAndTheRobotStandsThere) {
  Inbox<nav_msgs::Odometry> odom("/wall/odom"), truth("/wall/ground_truth");
  Inbox<std_msgs::String> events("/wall/sim/events");
  const auto node = start("/wall", {});
  ASSERT_TRUE(spin_until([&] { return !odom.empty() && !truth.empty(); }, 30)) << node->log();
  ros::Publisher cmd = session().nh->advertise<geometry_msgs::Twist>("/wall/cmd_vel", 10);
  ASSERT_TRUE(spin_until(
      [&] { return cmd.getNumSubscribers() > 0 && events.sub.getNumPublishers() > 0; }, 10));

  ASSERT_TRUE(publish_until(
      cmd, twist(0.3), [&] { return !events.empty(); }, 20))
      << node->log();
  EXPECT_NE(events.last().data.find("collision"), std::string::npos) << events.last().data;
  EXPECT_NE(events.last().data.find("wall"), std::string::npos) << events.last().data;
  EXPECT_EQ(events.last().data.find('\n'), std::string::npos);
  ros::spinOnce();
  // The body's front (0.25 m ahead of the base) at the wall.
  const double x = truth.last().pose.pose.position.x;
  EXPECT_NEAR(x, kWallX - 0.25, 0.06);
  // Pushing on: it stands, with no second event.
  const double t = stamp(odom.last());
  ASSERT_TRUE(publish_until(
      cmd, twist(0.3), [&] { return stamp(odom.last()) >= t + 1.0; }, 10));
  EXPECT_NEAR(truth.last().pose.pose.position.x, x, 1e-9);
  EXPECT_EQ(odom.last().twist.twist.linear.x, 0.0);
  EXPECT_EQ(events.msgs.size(), 1u);
  EXPECT_EQ(lines_with(node->log(), "[ERROR]").size(), 1u) << node->log();
  // Backing away works, and driving into it again is a new event.
  const double t2 = stamp(odom.last());
  ASSERT_TRUE(publish_until(
      cmd, twist(-0.3), [&] { return stamp(odom.last()) >= t2 + 0.5; }, 10));
  EXPECT_LT(truth.last().pose.pose.position.x, x - 0.1);
  ASSERT_TRUE(publish_until(
      cmd, twist(0.3), [&] { return events.msgs.size() == 2; }, 10));
  EXPECT_NE(events.last().data.find("collision"), std::string::npos) << events.last().data;
}

TEST_F(SimNodeTest, CloudModePublishesOneCloudPerStandstill) {
  // The URDF from robot_description this time, not ~robot.
  ros::param::set("/cloud/robot_description",
                  strata::data::read_file(strata::test::pioneer_urdf()));
  Inbox<nav_msgs::Odometry> odom("/cloud/odom"), truth("/cloud/ground_truth");
  Inbox<sensor_msgs::PointCloud2> clouds("/cloud/cloud");
  Inbox<sensor_msgs::LaserScan> scans("/cloud/scan");
  const auto node = start("/cloud", {"_scan_mode:=cloud"}, true, false);
  ASSERT_TRUE(spin_until([&] { return !odom.empty(); }, 30)) << node->log();
  ros::Publisher cmd = session().nh->advertise<geometry_msgs::Twist>("/cloud/cmd_vel", 10);
  ASSERT_TRUE(spin_until([&] { return cmd.getNumSubscribers() > 0; }, 10));

  // Standing at the start: after 0.5 s, 4 x 81 lines at 75 Hz.
  const double sweep = 0.5 + 324 * kDt;
  ASSERT_TRUE(spin_until([&] { return !clouds.empty(); }, 30)) << node->log();
  const sensor_msgs::PointCloud2 first = clouds.last();
  EXPECT_NEAR(first.header.stamp.toSec(), sweep, 2 * kDt);
  EXPECT_EQ(first.header.frame_id, "base_link");
  ASSERT_EQ(first.fields.size(), 3u);
  EXPECT_EQ(first.fields[2].name, "z");
  EXPECT_EQ(first.fields[2].datatype, sensor_msgs::PointField::FLOAT32);
  // The wall's face, x = 2 in the base frame: no point beyond it, many on it.
  auto wall_points = [](const sensor_msgs::PointCloud2& c, double wall_x) {
    int on = 0, beyond = 0;
    sensor_msgs::PointCloud2ConstIterator<float> x(c, "x"), z(c, "z");
    for (; x != x.end(); ++x, ++z) {
      if (std::abs(*x - wall_x) < 0.02 && *z > 0.0) ++on;
      if (*x > wall_x + 0.02) ++beyond;
    }
    return std::pair{on, beyond};
  };
  EXPECT_GT(first.width, 10000u);
  const auto [on, beyond] = wall_points(first, kWallX);
  EXPECT_GT(on, 1000);
  EXPECT_EQ(beyond, 0);

  // Drive 1 s, stop: the next cloud comes half a second after the stop plus a sweep.
  const double t = stamp(odom.last());
  ASSERT_TRUE(publish_until(
      cmd, twist(0.3), [&] { return stamp(odom.last()) >= t + 1.0; }, 10));
  ASSERT_TRUE(publish_until(
      cmd, twist(0.0), [&] { return odom.last().twist.twist.linear.x == 0.0; }, 10));
  // The end of the last tick that moved; the test may have seen a few more since.
  double t_stop = 0.0;
  for (const auto& m : odom.msgs) {
    if (m->twist.twist.linear.x != 0.0) t_stop = stamp(*m);
  }
  ASSERT_TRUE(spin_until([&] { return clouds.msgs.size() == 2; }, 30)) << node->log();
  const sensor_msgs::PointCloud2 second = clouds.last();
  EXPECT_NEAR(second.header.stamp.toSec(), t_stop + sweep, 2 * kDt);
  const double moved = truth.last().pose.pose.position.x;
  EXPECT_GT(moved, 0.25);
  EXPECT_GT(wall_points(second, kWallX - moved).first, 1000);
  // Standing on: no more clouds, and no laser lines at all in this mode.
  ASSERT_TRUE(
      spin_until([&] { return stamp(odom.last()) >= second.header.stamp.toSec() + 6.0; }, 10));
  EXPECT_EQ(clouds.msgs.size(), 2u);
  EXPECT_TRUE(scans.empty());
  // Latched: a client subscribing now gets the cloud of where the robot stands.
  Inbox<sensor_msgs::PointCloud2> late("/cloud/cloud");
  ASSERT_TRUE(spin_until([&] { return !late.empty(); }, 10));
  EXPECT_EQ(late.last().header.stamp, second.header.stamp);
}

TEST_F(SimNodeTest, BadParametersEndTheNodeWithOneFatalLine) {
  std::string no_tilt = strata::data::read_file(strata::test::pioneer_urdf());
  const std::string tilt = "<joint name=\"tilt_joint\" type=\"revolute\">";
  ASSERT_NE(no_tilt.find(tilt), std::string::npos);
  no_tilt.replace(no_tilt.find(tilt), tilt.size(), "<joint name=\"tilt_joint\" type=\"fixed\">");
  const std::string no_tilt_path = (dir_ / "no_tilt.urdf").string();
  std::ofstream(no_tilt_path) << no_tilt;
  struct Case {
    std::vector<std::string> params;
    bool with_world, with_robot;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{}, false, true, "~world is not set"},
      {{"_world:=" + (dir_ / "missing.sdf").string()}, false, true, "missing.sdf"},
      {{}, true, false, "no robot"},
      {{"_robot:=" + (dir_ / "missing.urdf").string()}, true, false, "missing.urdf"},
      {{"_robot:=" + no_tilt_path}, true, false, "one tilt"},
      {{"_start_x:=30"}, true, true, "off the world"},
      {{"_start_x:=2.1"}, true, true, "inside geometry"},
      {{"_scan_mode:=sweep"}, true, true, "~scan_mode"},
      {{"_noise:=1"}, true, true, "~noise must be a bool"},
      {{"_cmd_vel_timeout:=-1"}, true, true, "~cmd_vel_timeout"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const auto node = start("/bad" + std::to_string(i), c.params, c.with_world, c.with_robot);
    const auto code = node->wait_exit(std::chrono::seconds(20));
    ASSERT_TRUE(code) << "case " << i << " still runs: " << node->log();
    EXPECT_NE(*code, 0) << "case " << i;
    const std::vector<std::string> fatal = lines_with(node->log(), "FATAL");
    ASSERT_EQ(fatal.size(), 1u) << "case " << i << ": " << node->log();
    EXPECT_NE(fatal[0].find(c.message), std::string::npos) << "case " << i << ": " << fatal[0];
  }
}

}  // namespace
