#include "ros_nodes/node_requests.hpp"

#include <chrono>
#include <exception>
#include <thread>

#include "run/interrupt.hpp"

namespace strata::apps {

NodeRequests::NodeRequests(::ros::NodeHandle& pnh, Save save) : save_(std::move(save)) {
  pause_ = pnh.advertiseService("pause", &NodeRequests::on_pause, this);
  resume_ = pnh.advertiseService("resume", &NodeRequests::on_resume, this);
  save_srv_ = pnh.advertiseService("save_map", &NodeRequests::on_save, this);
}

NodeRequests::~NodeRequests() {
  bool answering = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    answering = waiting_ > 0;
    done_.notify_all();
  }
  // A server's shutdown drops its connections before it waits for the callbacks under way, so
  // an answer given just now could be lost: the waiting calls get their answers out first (a
  // callback writes its response as it returns, on the spinner's thread).
  if (!answering) return;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (waiting_ > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

bool NodeRequests::on_pause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  if (paused_.exchange(true)) {
    res.success = false;
    res.message = "already paused";
    return true;
  }
  // Answered once the loop stands at its safe point, so that the caller knows nothing moves.
  std::unique_lock<std::mutex> lock(mutex_);
  ++waiting_;
  done_.wait_for(lock, std::chrono::seconds(120), [&] { return standing_ || closing_; });
  --waiting_;
  res.success = standing_;
  res.message = res.success ? "paused: the robot stands until ~resume"
                : closing_  ? "the exploration loop has ended"
                            : "pause requested; the loop did not reach a safe point within 120 s";
  return true;
}

bool NodeRequests::on_resume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  res.success = paused_.exchange(false);
  res.message = res.success ? "resumed" : "not paused";
  return true;
}

bool NodeRequests::on_save(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t ticket = ++asked_;
  // The loop reaches a safe point at least after every scan and decision; a drive between two
  // scans takes well under this.
  ++waiting_;
  done_.wait_for(lock, std::chrono::seconds(120), [&] { return served_ >= ticket || closing_; });
  --waiting_;
  if (served_ < ticket) {
    res.success = false;
    res.message = closing_ ? "the exploration loop has ended"
                           : "the exploration loop did not reach a safe point within 120 s";
    return true;
  }
  res.success = answer_ok_;
  res.message = answer_;
  return true;
}

void NodeRequests::serve_saves() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (served_ == asked_) return;
  try {
    answer_ = "wrote " + save_("");
    answer_ok_ = true;
  } catch (const std::exception& e) {
    answer_ = e.what();
    answer_ok_ = false;
  }
  served_ = asked_;
  done_.notify_all();
}

void NodeRequests::serve(const exploration::Explorer&) {
  serve_saves();
  if (!paused_) return;
  ROS_INFO("paused; call ~resume to go on");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    standing_ = true;
    done_.notify_all();
  }
  while (paused_ && ::ros::ok() && !InterruptRequest::requested()) {
    ::ros::WallDuration(0.05).sleep();
    serve_saves();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  standing_ = false;
}

}  // namespace strata::apps
