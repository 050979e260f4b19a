#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <strata/data/parse_error.hpp>
#include <strata/ros/line_sweeps.hpp>

#include "bag_index.hpp"

namespace strata::ros::detail {
namespace {

struct Line {
  ::ros::Time stamp, record;
  std::string frame;
};

}  // namespace

std::vector<BagScan> index_lines(const BagContext& ctx, const std::string& sensor_frame,
                                 double max_line_gap) {
  std::vector<Line> lines;
  std::set<std::string> checked{ctx.base_frame};
  for (const rosbag::MessageInstance& m : rosbag::View(*ctx.bag, rosbag::TopicQuery(ctx.topic))) {
    const sensor_msgs::LaserScan::ConstPtr line = m.instantiate<sensor_msgs::LaserScan>();
    if (!line) continue;
    Line l{line->header.stamp, m.getTime(), strip_slash(line->header.frame_id)};
    if (l.frame.empty()) continue;  // cannot be placed; counted with the unposed lines below
    if (checked.insert(l.frame).second) {
      ctx.tf->require_frame(l.frame, "header.frame_id of " + ctx.topic);
    }
    lines.push_back(std::move(l));
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const Line& a, const Line& b) { return a.stamp < b.stamp; });

  // The sweep rule needs each line's tilt and pan; a line tf cannot place is left out.
  std::vector<Line> posed;
  std::vector<LineOrientation> orientations;
  std::string first_error;
  for (Line& l : lines) {
    std::string error;
    const auto T = ctx.tf->lookup(ctx.base_frame, l.frame, l.stamp.toSec(), error);
    if (!T) {
      if (first_error.empty()) first_error = error;
      continue;
    }
    orientations.push_back(line_orientation(T->linear(), l.stamp.toSec()));
    posed.push_back(std::move(l));
  }
  if (posed.empty()) {
    throw data::ParseError::in_file(
        ctx.bag_file, "no line of " + ctx.topic + " can be placed: " +
                          (first_error.empty() ? "none has a frame_id" : first_error));
  }

  const std::vector<std::size_t> starts = scan_starts(orientations, max_line_gap);
  std::vector<BagScan> scans;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::size_t a = starts[k], b = k + 1 < starts.size() ? starts[k + 1] : posed.size();
    BagScan s;
    s.stamp = posed[a].stamp;
    s.name = scan_name(ctx.topic, s.stamp);
    s.frame = sensor_frame.empty() ? ctx.base_frame : sensor_frame;
    s.record_first = s.record_last = posed[a].record;
    for (std::size_t i = a; i < b; ++i) {
      s.record_first = std::min(s.record_first, posed[i].record);
      s.record_last = std::max(s.record_last, posed[i].record);
      s.line_stamps.push_back(posed[i].stamp);
    }
    std::sort(s.line_stamps.begin(), s.line_stamps.end());
    ctx.pose(s, s.frame);
    scans.push_back(std::move(s));
  }
  return scans;
}

std::vector<Eigen::Vector3f> read_lines(const BagContext& ctx, const BagScan& scan) {
  const Eigen::Isometry3d T_sensor_odom = (scan.T_odom_base * scan.T_base_sensor).inverse();
  std::vector<Eigen::Vector3f> points;
  std::set<::ros::Time> done;  // a line recorded twice is taken once
  rosbag::View view(*ctx.bag, rosbag::TopicQuery(ctx.topic), scan.record_first, scan.record_last);
  for (const rosbag::MessageInstance& m : view) {
    const sensor_msgs::LaserScan::ConstPtr line = m.instantiate<sensor_msgs::LaserScan>();
    if (!line ||
        !std::binary_search(scan.line_stamps.begin(), scan.line_stamps.end(), line->header.stamp) ||
        !done.insert(line->header.stamp).second) {
      continue;
    }
    const double t = line->header.stamp.toSec();
    std::string error;
    const auto T_base_laser = ctx.tf->lookup(ctx.base_frame, line->header.frame_id, t, error);
    if (!T_base_laser) throw std::runtime_error(error);
    // The base where it was at this line; where odometry does not reach, where it was at the
    // scan's stamp.
    const Eigen::Isometry3d T_odom_base = ctx.odom_base(t, error).value_or(scan.T_odom_base);
    const Eigen::Isometry3f T = (T_sensor_odom * T_odom_base * *T_base_laser).cast<float>();
    for (std::size_t j = 0; j < line->ranges.size(); ++j) {
      const float r = line->ranges[j];
      // REP 117: a range outside [range_min, range_max] (or not finite) is no return.
      if (!std::isfinite(r) || r < line->range_min || r > line->range_max) continue;
      const double angle = line->angle_min + static_cast<double>(j) * line->angle_increment;
      const Eigen::Vector3f dir(static_cast<float>(std::cos(angle)),
                                static_cast<float>(std::sin(angle)), 0.0f);
      points.push_back(T * (r * dir));
    }
  }
  if (done.size() != scan.line_stamps.size()) {
    throw std::runtime_error(std::to_string(scan.line_stamps.size() - done.size()) + " of its " +
                             std::to_string(scan.line_stamps.size()) +
                             " lines are no longer in the bag");
  }
  return points;
}

}  // namespace strata::ros::detail
