#pragma once
/// @file One ROS master and one roscpp node per test executable: roscpp initialises once per
/// process, so the suite's tests share them (each test uses names of its own).

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <memory>

#include "ros/ros_master.hpp"

namespace strata::ros::test {

class RosEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    master_ = std::make_unique<RosMaster>();
    int argc = 0;
    ::ros::init(argc, nullptr, "strata_ros_tests",
                ::ros::init_options::NoSigintHandler | ::ros::init_options::AnonymousName);
    ::ros::start();
  }
  void TearDown() override {
    ::ros::shutdown();
    ::ros::waitForShutdown();
    master_.reset();
  }
  static const RosMaster& master() { return *instance()->master_; }
  static RosEnvironment* instance() {
    static RosEnvironment* env =
        static_cast<RosEnvironment*>(::testing::AddGlobalTestEnvironment(new RosEnvironment));
    return env;
  }

 private:
  std::unique_ptr<RosMaster> master_;
};

}  // namespace strata::ros::test
