#include "follow_path.hpp"

#include <algorithm>
#include <cmath>

namespace strata::exploration {

double polyline_length(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

planning::PlanResult straight_segments_along(const planning::MlsPlanner& planner,
                                             const std::vector<Eigen::Vector3d>& points,
                                             std::optional<double> start_yaw) {
  planning::PlanResult out;
  std::vector<Eigen::Vector3d> chain;
  // Points closer than half a cell to the previous one add nothing but a turn towards a
  // centimetre's offset (the start's own cell centre, say).
  const double min_gap = 0.5 * planner.graph().resolution;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const bool last = k + 1 == points.size();
    if (!chain.empty() && (points[k] - chain.back()).head<2>().norm() < (last ? 1e-3 : min_gap))
      continue;
    chain.push_back(points[k]);
  }
  if (chain.size() < 2) {
    out.status = planning::PlanStatus::exact;
    out.waypoints = chain;
    return out;
  }
  // The last two waypoints and a candidate: the new segment and the turn before it.
  const auto valid = [&](const std::vector<Eigen::Vector3d>& w, const Eigen::Vector3d& p) {
    std::vector<Eigen::Vector3d> local;
    if (w.size() >= 2) local.push_back(w[w.size() - 2]);
    local.push_back(w.back());
    local.push_back(p);
    const std::optional<double> yaw = w.size() >= 2 ? std::nullopt : start_yaw;
    return planner.check_path(local, yaw).valid;
  };
  // From each waypoint: the farthest point of the chain (within `horizon` points) that a
  // straight segment reaches, each of the next dozen points tried where it is and then moved by
  // up to `shift` cells (nearest first): a Dijkstra path hugs one side of a door that the footprint
  // only passes near its middle, and a waypoint inside a door has no room to turn.
  const double res = planner.graph().resolution;
  const int shift = 3;
  const std::size_t horizon = 60;
  std::vector<Eigen::Vector2d> offsets{{0.0, 0.0}};
  for (int ring = 1; ring <= shift; ++ring) {
    for (int dy = -ring; dy <= ring; ++dy) {
      for (int dx = -ring; dx <= ring; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) == ring) offsets.emplace_back(dx * res, dy * res);
      }
    }
  }
  std::vector<Eigen::Vector3d> w{chain.front()};
  std::size_t i = 0;
  while (i + 1 < chain.size()) {
    bool advanced = false;
    const std::size_t far = std::min(chain.size() - 1, i + horizon);
    for (std::size_t j = far; j > i && !advanced; --j) {
      // The goal stays where it is, and so do points beyond the next dozen (a door is passed
      // within them): a failing search costs about 60 + 12 x 49 segment checks.
      const std::size_t tries = (j + 1 == chain.size() || j > i + 12) ? 1 : offsets.size();
      for (std::size_t k = 0; k < tries && !advanced; ++k) {
        const Eigen::Vector3d p = chain[j] + Eigen::Vector3d(offsets[k].x(), offsets[k].y(), 0.0);
        // A waypoint before the goal needs room to turn: the straight path from the last waypoint
        // continued by a centimetre says whether the footprint can turn at p.
        const Eigen::Vector3d dir = (p - w.back()).normalized();
        if (valid(w, p) &&
            (j + 1 == chain.size() || planner.check_path({w.back(), p, p + 0.01 * dir}).valid)) {
          w.push_back(p);
          chain[j] = p;
          i = j;
          advanced = true;
        }
      }
    }
    if (!advanced) {
      out.status = planning::PlanStatus::no_path;
      out.message =
          "the patch path cannot be followed past waypoint " + std::to_string(w.size() - 1);
      return out;
    }
  }
  out.status = planning::PlanStatus::exact;
  out.waypoints = w;
  out.length = polyline_length(w);
  out.cost = out.length;  // not eq. (1) summed along the segments: the loop reads only the length
  return out;
}

}  // namespace strata::exploration
