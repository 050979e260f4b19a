#pragma once
/// @file The explore node's services: ~pause, ~resume and ~save_map (std_srvs/Trigger). They
/// arrive on the spinner's thread while the loop runs on the main thread, and the loop is not
/// thread-safe, so a service call only records the request; the main thread serves it at its
/// next safe point (after a scan, after a decision, between steps) and the caller waits for
/// that. While paused the loop stays at its safe point: the robot stands, the services answer;
/// ~pause answers once it stands there.

#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <strata/exploration/explorer.hpp>
#include <string>

namespace strata::apps {

class NodeRequests {
 public:
  /// `save(dir)` writes the map into `dir` (empty: the node's output folder) and returns the
  /// file written; it throws on failure.
  using Save = std::function<std::string(const std::string& dir)>;
  NodeRequests(::ros::NodeHandle& pnh, Save save);
  /// Answers the calls still waiting for a safe point: the loop that would serve them is gone.
  ~NodeRequests();

  /// Serves pending save requests; while paused, waits here (serving) until resumed or shut down.
  void serve(const exploration::Explorer& explorer);

  bool paused() const { return paused_; }
  /// Service calls received and waiting for a safe point (or for the node to close).
  int waiting() const { return waiting_; }

 private:
  bool on_pause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool on_resume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool on_save(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void serve_saves();

  Save save_;
  std::atomic<bool> paused_{false};
  std::atomic<int> waiting_{0};
  std::mutex mutex_;
  std::condition_variable done_;
  std::uint64_t asked_ = 0, served_ = 0;
  std::string answer_;
  bool answer_ok_ = false;
  bool standing_ = false;  // the main thread waits in the pause
  bool closing_ = false;   // no safe point comes any more
  ::ros::ServiceServer pause_, resume_, save_srv_;
};

}  // namespace strata::apps
