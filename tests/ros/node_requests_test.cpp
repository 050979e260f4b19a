// The explore node's services against a loop that is gone: a pending call ends with the node.
#include "ros_nodes/node_requests.hpp"

#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "ros/ros_environment.hpp"

namespace strata::apps {
namespace {

const auto* const kEnvironment = strata::ros::test::RosEnvironment::instance();

TEST(NodeRequests, APendingPauseAndSaveEndWhenTheNodeCloses) {
  ::ros::CallbackQueue queue;
  ::ros::NodeHandle pnh("/requests_test");
  pnh.setCallbackQueue(&queue);
  ::ros::AsyncSpinner spinner(2, &queue);
  spinner.start();
  auto requests =
      std::make_unique<NodeRequests>(pnh, [](const std::string&) { return std::string("x"); });
  std::atomic<int> answered{0};
  std_srvs::Trigger pause, save;
  std::thread pause_caller([&] {
    ::ros::service::call("/requests_test/pause", pause);
    ++answered;
  });
  std::thread save_caller([&] {
    ::ros::service::call("/requests_test/save_map", save);
    ++answered;
  });
  // Both calls wait for a safe point of a loop that never comes (it has ended). Closing before
  // a call has reached the server would fail that call instead (a loaded machine may take over
  // a second to connect it), so the test waits until both are there.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (requests->waiting() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(requests->waiting(), 2);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(answered, 0);
  const auto t0 = std::chrono::steady_clock::now();
  requests.reset();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  pause_caller.join();
  save_caller.join();
  EXPECT_EQ(answered, 2);
  EXPECT_FALSE(pause.response.success);
  EXPECT_FALSE(save.response.success);
  EXPECT_NE(pause.response.message, "");
  EXPECT_NE(save.response.message, "");
  spinner.stop();
}

}  // namespace
}  // namespace strata::apps
