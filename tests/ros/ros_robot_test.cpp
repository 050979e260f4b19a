// RosRobot against a fake base in the test: a differential drive integrating cmd_vel into
// odometry, laser joints that go where they are told, a wall that stops it. What the robot
// does over real topics, with known truth; the simulator behind the same topics is
// strata_sim_node's test.
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <strata/data/atomic_file.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/ros/conversions.hpp>
#include <strata/ros/ros_robot.hpp>
#include <strata/ros/scan_messages.hpp>
#include <thread>

#include "robot/robot_fixtures.hpp"
#include "ros/ros_environment.hpp"

namespace strata::ros {
namespace {

const auto* const kEnvironment = test::RosEnvironment::instance();

robot::RobotModel pioneer() { return robot::load_robot_model(strata::test::pioneer_urdf()); }

RosRobotParams params_for(const std::string& ns) {
  RosRobotParams p;
  p.topics.cmd_vel = ns + "/cmd_vel";
  p.topics.odom = ns + "/odom";
  p.topics.joint_states = ns + "/joint_states";
  p.topics.joint_command = ns + "/joint_command";
  p.topics.scan = ns + "/scan";
  p.events_topic = ns + "/events";
  p.message_timeout = 2.0;
  p.stall_time = 1.0;
  return p;
}

/// Integrates cmd_vel at 200 Hz (wall time); x never passes wall_x.
class FakeBase {
 public:
  FakeBase(const std::string& ns, const robot::RobotModel& model, double wall_x = 1e9)
      : model_(model), wall_x_(wall_x) {
    nh_.setCallbackQueue(&queue_);
    odom_ = nh_.advertise<nav_msgs::Odometry>(ns + "/odom", 10);
    joints_ = nh_.advertise<sensor_msgs::JointState>(ns + "/joint_states", 10);
    events_ = nh_.advertise<std_msgs::String>(ns + "/events", 10);
    cmd_ = nh_.subscribe<geometry_msgs::Twist>(ns + "/cmd_vel", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      v_ = m->linear.x;
      w_ = m->angular.z;
    });
    jcmd_ =
        nh_.subscribe<sensor_msgs::JointState>(ns + "/joint_command", 10, [this](const auto& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          pan_ = m->position.at(0);
          tilt_ = m->position.at(1);
        });
    spinner_.start();
    thread_ = std::thread([this] { loop(); });
  }
  ~FakeBase() {
    stop_ = true;
    thread_.join();
    spinner_.stop();
  }
  void report(const std::string& event) {
    std_msgs::String s;
    s.data = event;
    events_.publish(s);
  }
  Eigen::Vector3d pose() {
    std::lock_guard<std::mutex> lock(mutex_);
    return {x_, y_, yaw_};
  }

 private:
  void loop() {
    const double dt = 0.005;
    while (!stop_) {
      nav_msgs::Odometry o;
      sensor_msgs::JointState j;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        yaw_ += w_ * dt;
        const double nx = x_ + v_ * std::cos(yaw_) * dt;
        if (nx < wall_x_) x_ = nx;
        y_ += v_ * std::sin(yaw_) * dt;
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        T.translation() = Eigen::Vector3d(x_, y_, 0.0);
        o.pose.pose = to_pose_msg(T);
        j.name = {model_.pan_joint().name, model_.tilt_joint().name};
        j.position = {pan_, tilt_};
      }
      o.header.stamp = j.header.stamp = ::ros::Time::now();
      o.header.frame_id = "odom";
      odom_.publish(o);
      joints_.publish(j);
      std::this_thread::sleep_for(std::chrono::duration<double>(dt));
    }
  }

  const robot::RobotModel& model_;
  const double wall_x_;
  ::ros::NodeHandle nh_;
  ::ros::CallbackQueue queue_;
  ::ros::AsyncSpinner spinner_{1, &queue_};
  ::ros::Publisher odom_, joints_, events_;
  ::ros::Subscriber cmd_, jcmd_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  double x_ = 0, y_ = 0, yaw_ = 0, v_ = 0, w_ = 0, pan_ = 0, tilt_ = 0;
};

TEST(RosRobot, DrivesASegmentToItsEndByOdometry) {
  const robot::RobotModel model = pioneer();
  FakeBase base("/drive", model);
  ::ros::NodeHandle nh;
  RosRobot robot(nh, model, params_for("/drive"));
  const robot::FollowResult r =
      robot.follow_segment(Eigen::Vector2d(0.0, 0.6), robot::Direction::forward);
  EXPECT_EQ(r.reason, robot::StopReason::reached) << r.detail;
  EXPECT_NEAR(r.progress, 1.0, 0.05);
  const Eigen::Vector3d p = base.pose();
  EXPECT_NEAR(p.x(), 0.0, 0.03);
  EXPECT_NEAR(p.y(), 0.6, 0.03);
  EXPECT_NEAR(p.z(), M_PI / 2, 0.05);  // turned to face the goal first
  EXPECT_NEAR(r.distance, 0.6, 0.05);
  EXPECT_TRUE(r.T_odom_base.translation().isApprox(robot.odometry().translation(), 1e-2));
  // Backwards it keeps its heading and retraces the way.
  const robot::FollowResult back =
      robot.follow_segment(Eigen::Vector2d(0.0, 0.0), robot::Direction::backward);
  EXPECT_EQ(back.reason, robot::StopReason::reached) << back.detail;
  EXPECT_NEAR(base.pose().y(), 0.0, 0.03);
  EXPECT_NEAR(base.pose().z(), M_PI / 2, 0.05);
}

TEST(RosRobot, AStallIsACollisionAndAnEventEndsTheSegmentWithItsReason) {
  const robot::RobotModel model = pioneer();
  FakeBase base("/stall", model, 0.3);
  ::ros::NodeHandle nh;
  RosRobot robot(nh, model, params_for("/stall"));
  const robot::FollowResult r =
      robot.follow_segment(Eigen::Vector2d(1.0, 0.0), robot::Direction::forward);
  EXPECT_EQ(r.reason, robot::StopReason::collision);
  EXPECT_NE(r.detail.find("no progress"), std::string::npos) << r.detail;
  EXPECT_NEAR(r.progress, 0.3, 0.05);

  std::thread reporter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    base.report("fall: a wheel went over the edge of 'ledge'");
  });
  const robot::FollowResult f =
      robot.follow_segment(Eigen::Vector2d(0.0, -2.0), robot::Direction::forward);
  reporter.join();
  EXPECT_EQ(f.reason, robot::StopReason::fall);
  EXPECT_NE(f.detail.find("ledge"), std::string::npos) << f.detail;
}

TEST(RosRobot, ATopicNobodyPublishesTimesOutNamingIt) {
  RosRobotParams p = params_for("/nobody");
  p.message_timeout = 0.5;
  ::ros::NodeHandle nh;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    RosRobot robot(nh, pioneer(), p);
    FAIL() << "a robot without odometry was accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/nobody/odom"), std::string::npos) << m;
    EXPECT_NE(m.find("timed out"), std::string::npos) << m;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(RosRobot, ATfFrameThatNeverArrivesTimesOutNamingIt) {
  const robot::RobotModel model = pioneer();
  FakeBase base("/notf", model);
  RosRobotParams p = params_for("/notf");
  p.odometry_from_topic = false;  // tf odom -> base, which nobody sends
  p.message_timeout = 0.5;
  ::ros::NodeHandle nh;
  try {
    RosRobot robot(nh, model, p);
    FAIL() << "a robot without tf was accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'odom'"), std::string::npos) << m;
    EXPECT_NE(m.find("'" + model.base_link() + "'"), std::string::npos) << m;
  }
}

TEST(RosRobot, OdometryByTfEndsASegmentOnAnInterruptOrWhenTfStops) {
  const robot::RobotModel model = pioneer();
  FakeBase base("/tfodom", model);
  std::atomic<bool> broadcasting{true}, stop{false};
  std::thread tf_thread([&] {
    tf2_ros::TransformBroadcaster tf;
    while (!stop) {
      if (broadcasting) {
        const Eigen::Vector3d q = base.pose();
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::AngleAxisd(q.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        T.translation() = Eigen::Vector3d(q.x(), q.y(), 0.0);
        geometry_msgs::TransformStamped t;
        t.header.stamp = ::ros::Time::now();
        t.header.frame_id = "odom";
        t.child_frame_id = model.base_link();
        t.transform = to_transform_msg(T);
        tf.sendTransform(t);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  RosRobotParams p = params_for("/tfodom");
  p.odometry_from_topic = false;
  p.message_timeout = 0.5;
  p.stall_time = 30.0;  // neither end may come from a stall
  ::ros::NodeHandle nh;
  {
    RosRobot robot(nh, model, p);
    robot.interrupt_requested = [] { return true; };
    EXPECT_THROW(robot.follow_segment(Eigen::Vector2d(1.0, 0.0), robot::Direction::forward),
                 RobotInterrupted);
    robot.interrupt_requested = nullptr;
    broadcasting = false;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const robot::FollowResult r =
          robot.follow_segment(Eigen::Vector2d(2.0, 0.0), robot::Direction::forward);
      ADD_FAILURE() << "a segment without tf ended with " << robot::to_string(r.reason) << ": "
                    << r.detail;
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("timed out"), std::string::npos) << m;
      EXPECT_NE(m.find("'" + model.base_link() + "'"), std::string::npos) << m;
    }
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  }
  stop = true;
  tf_thread.join();
}

/// A fake base whose laser comes as assembled clouds, which the test publishes (latched) on
/// `<ns>/cloud`.
struct CloudBase {
  robot::RobotModel model = pioneer();
  std::string ns;
  FakeBase base{ns, model};
  RosRobotParams params = cloud_params(ns);
  ::ros::NodeHandle nh;
  ::ros::Publisher clouds = nh.advertise<sensor_msgs::PointCloud2>(params.topics.cloud, 1, true);

  explicit CloudBase(std::string name) : ns(std::move(name)) {}
  /// Publishes `cloud` stamped now, in the base frame; returns the stamp [s].
  double publish(sensor_msgs::PointCloud2 cloud) {
    cloud.header.stamp = ::ros::Time::now();
    cloud.header.frame_id = model.base_link();
    clouds.publish(cloud);
    return cloud.header.stamp.toSec();
  }
  static RosRobotParams cloud_params(const std::string& ns) {
    RosRobotParams p = params_for(ns);
    p.scan_mode = ScanMode::cloud;
    p.topics.cloud = ns + "/cloud";
    return p;
  }
};

TEST(RosRobot, AMalformedCloudIsARobotErrorNamingItsTopic) {
  CloudBase rig("/badcloud");
  rig.publish(sensor_msgs::PointCloud2{});  // no x, y, z fields
  RosRobot robot(rig.nh, rig.model, rig.params);
  try {
    robot.take_scan(data::TiltScanPattern{});
    ADD_FAILURE() << "a cloud without points was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/badcloud/cloud"), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a runtime_error (the node writes its outputs on those): " << e.what();
  }
}

// In cloud mode a scan is the first cloud stamped after the robot came to rest. A segment it
// did not move on (its goal where it stands) leaves the last cloud current instead of making the
// scan wait for one the base never sweeps (a base sweeps after it has moved); after a move the
// scan waits for the next cloud.
TEST(RosRobot, ACloudScanAfterASegmentWithoutMotionTakesTheLastCloud) {
  CloudBase rig("/stillcloud");
  const auto publish = [&] {
    return rig.publish(make_cloud({{"x"}, {"y"}, {"z"}}, {2.0f, 0.0f, 0.0f}));  // 2 m ahead
  };
  const double first = publish();
  RosRobot robot(rig.nh, rig.model, rig.params);
  EXPECT_NEAR(robot.take_scan(data::TiltScanPattern{}).scan.stamp, first, 1e-6);

  const Eigen::Vector2d here = robot.odometry().translation().head<2>();
  const robot::Direction ahead = robot::Direction::forward;
  EXPECT_EQ(robot.follow_segment(here, ahead).reason, robot::StopReason::reached);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NEAR(robot.take_scan(data::TiltScanPattern{}).scan.stamp, first, 1e-6);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0)
      << "the scan waited for a cloud";

  EXPECT_EQ(robot.follow_segment(here + Eigen::Vector2d(0.2, 0.0), ahead).reason,
            robot::StopReason::reached);
  std::thread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    publish();
  });
  const double stamp = robot.take_scan(data::TiltScanPattern{}).scan.stamp;
  later.join();
  EXPECT_GT(stamp, first + 0.1) << "after a move the scan is the next cloud";
}

TEST(RosRobot, TheModelComesFromRobotDescriptionOrAClearError) {
  ::ros::NodeHandle nh("/model_test");
  EXPECT_THROW(model_from_parameter(nh), std::runtime_error);
  try {
    model_from_parameter(nh);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/model_test/robot_description"), std::string::npos)
        << e.what();
  }
  nh.setParam("robot_description", data::read_file(strata::test::pioneer_urdf()));
  EXPECT_EQ(model_from_parameter(nh).name(), pioneer().name());
  nh.setParam("robot_description", std::string("<robot name='x'/>"));
  EXPECT_ANY_THROW(model_from_parameter(nh));
  nh.setParam("robot_description", 3);
  EXPECT_THROW(model_from_parameter(nh), std::runtime_error);
}

TEST(RosRobot, BadParametersAreRejected) {
  RosRobotParams p;
  p.speed = -1.0;
  EXPECT_NE(validate(p), "");
  p = RosRobotParams{};
  p.message_timeout = NAN;
  EXPECT_NE(validate(p), "");
  EXPECT_EQ(validate(RosRobotParams{}), "");
}

}  // namespace
}  // namespace strata::ros
