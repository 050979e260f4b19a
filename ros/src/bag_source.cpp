#include <rosbag/bag.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <strata/data/parse_error.hpp>
#include <strata/ros/bag_source.hpp>
#include <system_error>
#include <utility>

#include "bag_index.hpp"

namespace strata::ros {
namespace {

namespace fs = std::filesystem;
using detail::BagContext;
using detail::BagScan;

class BagSource final : public data::ScanSource {
 public:
  BagSource(data::SourceInfo info, BagContext ctx, std::vector<BagScan> scans, bool lines)
      : info_(std::move(info)), ctx_(std::move(ctx)), scans_(std::move(scans)), lines_(lines) {}

  std::size_t size() const override { return scans_.size(); }
  const data::SourceInfo& info() const override { return info_; }
  std::string name(std::size_t i) const override { return at(i, "ScanSource::name").name; }

  data::SourceScan read(std::size_t i) const override {
    const BagScan& s = at(i, "ScanSource::read");
    const auto fail = [&](const std::string& reason) {
      return data::ParseError::in_file(ctx_.bag_file, s.name + ": " + reason);
    };
    if (!s.error.empty()) throw fail(s.error);
    data::SourceScan out;
    try {
      const std::lock_guard<std::mutex> lock(mutex_);  // a rosbag::Bag reads through one handle
      out.scan.points = lines_ ? detail::read_lines(ctx_, s) : detail::read_cloud(ctx_, s);
    } catch (const std::exception& e) {  // rosbag, serialization and our own errors
      throw fail(e.what());
    }
    out.index = i;
    out.name = s.name;
    out.scan.stamp = s.stamp.toSec();
    out.scan.T_world_sensor = s.T_odom_base * s.T_base_sensor;
    out.T_odom_base = s.T_odom_base;
    out.T_base_sensor = s.T_base_sensor;
    return out;
  }

 private:
  const BagScan& at(std::size_t i, const char* function) const {
    if (i >= scans_.size()) {
      throw std::out_of_range(std::string(function) + ": scan " + std::to_string(i) +
                              " of a bag with " + std::to_string(scans_.size()));
    }
    return scans_[i];
  }

  data::SourceInfo info_;
  BagContext ctx_;
  std::vector<BagScan> scans_;
  bool lines_;
  mutable std::mutex mutex_;
};

std::unique_ptr<rosbag::Bag> open_bag(const std::string& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw data::ParseError::in_file(file, "no such file");
  if (!fs::is_regular_file(file, ec)) throw data::ParseError::in_file(file, "not a file");
  auto bag = std::make_unique<rosbag::Bag>();
  try {
    bag->open(file, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw data::ParseError::in_file(file, std::string("not a readable ROS bag: ") + e.what());
  }
  return bag;
}

std::unique_ptr<data::ScanSource> open(const std::string& bag_file, const BagSourceOptions& o) {
  const bool lines = !o.scan_topic.empty();
  BagContext ctx;
  ctx.bag_file = bag_file;
  ctx.bag = open_bag(bag_file);
  ctx.topic = lines ? detail::require_topic(bag_file, *ctx.bag, o.scan_topic,
                                            "sensor_msgs/LaserScan", "--scan-topic")
                    : detail::require_topic(bag_file, *ctx.bag, o.cloud_topic,
                                            "sensor_msgs/PointCloud2", "--cloud-topic");
  if (!o.odom_topic.empty()) {
    const std::string topic = detail::require_topic(bag_file, *ctx.bag, o.odom_topic,
                                                    "nav_msgs/Odometry", "--odom-topic");
    ctx.odom = std::make_unique<detail::OdometryTrack>(bag_file, *ctx.bag, topic);
  }
  ctx.tf = std::make_unique<detail::BagTf>(bag_file, *ctx.bag);
  ctx.odom_frame = detail::strip_slash(o.odom_frame);
  ctx.base_frame = detail::strip_slash(o.base_frame);
  if (ctx.base_frame.empty()) {
    ctx.base_frame =
        ctx.odom && !ctx.odom->child_frame().empty() ? ctx.odom->child_frame() : "base_link";
  }
  if (!ctx.odom) {
    ctx.tf->require_frame(ctx.odom_frame,
                          "the odometry frame: without --odom-topic, poses come from tf " +
                              ctx.odom_frame + " -> " + ctx.base_frame);
  }
  // The base is needed in tf unless every scan is in it and odometry gives its poses; a scan
  // frame that is not the base is checked against tf when the scans are indexed.
  const std::string sensor_frame = detail::strip_slash(o.sensor_frame);
  if (!ctx.odom || lines || !sensor_frame.empty()) {
    ctx.tf->require_frame(ctx.base_frame, "the base frame");
  }
  if (!sensor_frame.empty()) ctx.tf->require_frame(sensor_frame, "--sensor-frame");

  std::vector<BagScan> scans =
      lines ? detail::index_lines(ctx, sensor_frame, o.max_line_gap) : detail::index_clouds(ctx);
  if (scans.empty()) {
    throw data::ParseError::in_file(bag_file, "no usable message on " + ctx.topic);
  }
  data::SourceInfo info;
  info.format = data::SourceFormat::rosbag;
  info.dir = bag_file;
  info.sensor = o.sensor;
  info.base_height = o.base_height;
  if (!info.base_height && ctx.base_frame != "base_footprint" &&
      ctx.tf->has_frame("base_footprint") && ctx.tf->has_frame(ctx.base_frame)) {
    if (const auto T = ctx.tf->latest("base_footprint", ctx.base_frame)) {
      info.base_height = T->translation().z();
    }
  }
  return std::make_unique<BagSource>(std::move(info), std::move(ctx), std::move(scans), lines);
}

}  // namespace

std::string validate(const BagSourceOptions& o) {
  if (o.cloud_topic.empty() == o.scan_topic.empty()) {
    return "give exactly one of a cloud topic and a scan topic";
  }
  if (detail::strip_slash(o.odom_frame).empty()) return "the odometry frame is empty";
  if (!(o.max_line_gap > 0.0) || !std::isfinite(o.max_line_gap)) {
    return "max_line_gap must be finite and > 0 s, got " + std::to_string(o.max_line_gap);
  }
  if (o.base_height && !std::isfinite(*o.base_height)) return "base_height is not finite";
  return data::validate(o.sensor);
}

std::unique_ptr<data::ScanSource> open_rosbag(const std::string& bag_file,
                                              const BagSourceOptions& options) {
  const std::string problem = validate(options);
  if (!problem.empty()) throw std::invalid_argument("open_rosbag: " + problem);
  try {
    return open(bag_file, options);
  } catch (const data::ParseError&) {
    throw;
  } catch (const std::exception& e) {  // rosbag's and serialization's, while indexing
    throw data::ParseError::in_file(bag_file, e.what());
  }
}

}  // namespace strata::ros
