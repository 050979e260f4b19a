// Paths as the robot drives them: shortening, description, re-validation and replanning.

#include <cmath>
#include <optional>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/planning/mls_planner.hpp>
#include <string>

#include "planner_impl.hpp"

namespace strata::planning {

using detail::read_state;
using detail::SurfaceState;

bool MlsPlanner::Impl::path_valid(const og::PathGeometric& path) const {
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    if (!si->isValid(path.getState(i))) return false;
    if (i + 1 < path.getStateCount() && !si->checkMotion(path.getState(i), path.getState(i + 1)))
      return false;
  }
  return true;
}

double MlsPlanner::Impl::motion_cost(const ob::State* a, const ob::State* b) const {
  return objective->motionCost(a, b).value();
}

void MlsPlanner::Impl::shorten(og::PathGeometric& path) const {
  std::vector<ob::State*>& states = path.getStates();
  const std::size_t n = states.size();
  if (n < 3) return;
  // Cost along the path up to each state, to compare a shortcut with what it replaces.
  std::vector<double> along(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    along[i] = along[i - 1] + motion_cost(states[i - 1], states[i]);
  std::vector<std::size_t> keep{0};
  std::size_t i = 0;
  while (i + 1 < n) {
    std::size_t next = i + 1;
    // The farthest state reachable straight, for no more than the path costs to it. The cost (a
    // walk without the footprint) is checked first: it rules out most shortcuts cheaply.
    for (std::size_t j = n - 1; j > i + 1; --j) {
      if (motion_cost(states[i], states[j]) > along[j] - along[i] + 1e-9) continue;
      if (si->checkMotion(states[i], states[j])) {
        next = j;
        break;
      }
    }
    keep.push_back(next);
    i = next;
  }
  if (keep.size() == n) return;
  og::PathGeometric shorter(si);
  for (const std::size_t k : keep) shorter.append(states[k]);
  path = shorter;
}

std::optional<double> MlsPlanner::Impl::moved_waypoint(const std::vector<ob::State*>& states,
                                                       std::size_t i, double step, int d,
                                                       double bound, ob::State* trial) const {
  const SurfaceState w = read_state(states[i]);
  const double a = 2.0 * M_PI * d / kMoveDirections;
  const double x = w.x + step * std::cos(a), y = w.y + step * std::sin(a);
  const auto ref = patch_near(surface, x, y, w.z);
  if (!ref) return std::nullopt;
  detail::write_state(trial, {x, y, w.yaw, map.patches(ref->cell)[ref->index].mean});
  const double c = motion_cost(states[i - 1], trial) + motion_cost(trial, states[i + 1]);
  // The cost first: it rules out most moves cheaply.
  if (c >= bound || !si->isValid(trial) || !si->checkMotion(states[i - 1], trial) ||
      !si->checkMotion(trial, states[i + 1])) {
    return std::nullopt;
  }
  return c;
}

void MlsPlanner::Impl::refine(og::PathGeometric& path) const {
  std::vector<ob::State*>& states = path.getStates();
  if (states.size() < 3) return;
  ob::State* trial = si->allocState();
  // Moves each waypoint between the ends where that makes its two segments cheaper and both stay
  // valid, in shrinking steps: the roadmap's vertices lie where they were sampled, not where the
  // cheapest path bends.
  for (const double step : {0.8, 0.4, 0.2, 0.1}) {
    for (int round = 0; round < 2; ++round) {
      bool moved = false;
      for (std::size_t i = 1; i + 1 < states.size(); ++i) {
        double best = motion_cost(states[i - 1], states[i]) + motion_cost(states[i], states[i + 1]);
        for (int d = 0; d < kMoveDirections; ++d) {
          const auto c = moved_waypoint(states, i, step, d, best - 1e-9, trial);
          if (!c) continue;
          best = *c;
          si->copyState(states[i], trial);
          moved = true;
        }
      }
      if (!moved) break;
    }
  }
  si->freeState(trial);
}

void MlsPlanner::Impl::keep_off(og::PathGeometric& path) const {
  std::vector<ob::State*>& states = path.getStates();
  if (states.size() < 3) return;
  ob::State* trial = si->allocState();
  ob::State* chosen = si->allocState();
  for (std::size_t i = 1; i + 1 < states.size(); ++i) {
    if (si->isValid(states[i]) && si->checkMotion(states[i - 1], states[i]) &&
        si->checkMotion(states[i], states[i + 1])) {
      continue;
    }
    double best = INFINITY;
    for (const double step : {0.1, 0.2, 0.3}) {
      for (int d = 0; d < kMoveDirections; ++d) {
        const auto c = moved_waypoint(states, i, step, d, best, trial);
        if (!c) continue;
        best = *c;
        si->copyState(chosen, trial);
      }
      if (std::isfinite(best)) break;  // the nearest ring that has room
    }
    if (std::isfinite(best)) si->copyState(states[i], chosen);
  }
  si->freeState(chosen);
  si->freeState(trial);
}

void MlsPlanner::Impl::describe(const og::PathGeometric& path, PlanResult& r) const {
  r.waypoints.clear();
  r.cost = 0.0;
  r.length = 0.0;
  SurfaceState a = read_state(path.getState(0));
  auto ref = patch_near(surface, a.x, a.y, a.z);
  r.waypoints.emplace_back(a.x, a.y, map.patches(ref->cell)[ref->index].mean);
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const SurfaceState b = read_state(path.getState(i));
    const WalkResult w = walk_segment(surface, *ref, {a.x, a.y}, {b.x, b.y}, 0.0, 0.0, false);
    r.cost += w.cost;
    r.length += w.length;
    ref = w.end;
    r.waypoints.emplace_back(b.x, b.y, map.patches(ref->cell)[ref->index].mean);
    a = b;
  }
}

PathCheck MlsPlanner::check_path(const std::vector<Eigen::Vector3d>& waypoints,
                                 std::optional<double> start_yaw) const {
  const Impl& m = *impl_;
  PathCheck check;
  auto fail = [&](std::size_t segment, std::string reason) {
    check.valid = false;
    check.first_invalid_segment = static_cast<int>(segment);
    check.reason = std::move(reason);
    return check;
  };
  // An empty path, or a waypoint that is not finite or beyond the map's range, is the caller's
  // error, not a path that became invalid.
  if (waypoints.empty())
    throw std::invalid_argument("MlsPlanner::check_path: the path has no waypoints");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    mapping::check_in_range(m.map, waypoints[i], "waypoint " + std::to_string(i),
                            "MlsPlanner::check_path");
  }
  if (start_yaw && !std::isfinite(*start_yaw)) {
    throw std::invalid_argument("MlsPlanner::check_path: start_yaw is not finite");
  }
  if (m.layer.revision != m.map.revision()) {
    return fail(0, "the traversability layer does not reflect the current map");
  }
  if (waypoints.size() == 1) {  // no segment to walk: the robot stays where it stands
    const Eigen::Vector3d& a = waypoints[0];
    const auto at = patch_near(m.surface, a.x(), a.y(), a.z());
    if (!at) return fail(0, "the waypoint is on no patch any more");
    if (traversability(m.surface, *at) <= 0.0f)
      return fail(0, "the waypoint is not traversable any more");
    return check;
  }
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const Eigen::Vector3d& a = waypoints[i];
    const Eigen::Vector3d& b = waypoints[i + 1];
    const auto from = patch_near(m.surface, a.x(), a.y(), a.z());
    const auto to = patch_near(m.surface, b.x(), b.y(), b.z());
    if (!from || !to) return fail(i, "a waypoint is on no patch any more");
    if (traversability(m.surface, *from) <= 0.0f)
      return fail(i, "a waypoint is not traversable any more");
    if (i > 0 && !turning_room(m.surface, *from, a.x(), a.y())) {
      return fail(i, "no room to turn at a waypoint any more");
    }
    const SurfaceState sa{a.x(), a.y(), 0.0, a.z()}, sb{b.x(), b.y(), 0.0, b.z()};
    if (!detail::robot_motion_valid(m.surface, sa, sb, i == 0, i == 0 ? start_yaw : std::nullopt)) {
      const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
      const WalkResult w =
          walk_segment(m.surface, *from, a.head<2>(), b.head<2>(), heading, heading, true);
      return fail(i, w.valid ? (w.end == *to ? "no room for the turn at the start"
                                             : "the segment ends on another level")
                             : w.reason);
    }
  }
  return check;
}

Revalidation MlsPlanner::revalidate(const std::vector<Eigen::Vector3d>& waypoints,
                                    std::optional<double> start_yaw) {
  Revalidation r;
  impl_->ensure_current();
  r.check = check_path(waypoints, start_yaw);
  if (r.check.valid) {
    r.plan.status = PlanStatus::exact;
    r.plan.waypoints = waypoints;
    og::PathGeometric p(impl_->si);
    ob::ScopedState<> st(impl_->space);
    for (const Eigen::Vector3d& w : waypoints) {
      detail::write_state(st.get(), {w.x(), w.y(), 0.0, w.z()});
      p.append(st.get());
    }
    if (!waypoints.empty()) impl_->describe(p, r.plan);
    return r;
  }
  if (waypoints.size() < 2) return r;
  r.replanned = true;
  r.plan = plan(waypoints.front(), waypoints.back(), start_yaw);
  return r;
}

}  // namespace strata::planning
