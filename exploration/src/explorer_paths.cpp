// The plans of the exploration loop: from the robot to a viewpoint in stages, and the back-out
// from a place no plan can start from.

#include <cmath>

#include "explorer_impl.hpp"
#include "follow_path.hpp"

namespace strata::exploration {

using detail::kDetourFactor;
using detail::kDetourSlack;

// A path from the robot to `goal`, in stages: OMPL; straight segments along the Dijkstra's
// patch path `along` (when OMPL finds none in its time: a door the roadmap has no poses in);
// the patch path again from a little ahead along the heading; and after half the failures
// allowed (and `unchecked_turn`), OMPL with the first turn unchecked.
//
// Starting ahead: the map's cells may make the footprint at the robot's own pose touch a wall
// it passed within centimetres (a door), so that no turn is allowed there. Driving straight on
// by less than the robot's length sweeps only what its body covers now (free: it stands there)
// and what its footprint covers ahead, which is what is checked. Turning in place where the
// footprint does not fit is not planned before that last stage: the simulator showed such
// turns, even by 22 degrees, to hit the wall.
planning::PlanResult Explorer::Impl::plan_to(planning::MlsPlanner& pl, const Eigen::Vector3d& start,
                                             double yaw, const Eigen::Vector3d& goal,
                                             const std::vector<Eigen::Vector3d>& along,
                                             int failures, bool unchecked_turn) {
  // From `p`: OMPL, then the patch path. From the places ahead only the patch path: OMPL
  // already had its time from the start, and each further query could take as long again.
  const auto from = [&](const Eigen::Vector3d& p, bool ompl) {
    std::vector<Eigen::Vector3d> chain{p};
    chain.insert(chain.end(), along.begin(), along.end());
    planning::PlanResult r;
    if (ompl) {
      r = pl.plan(p, goal, yaw);
      if (r.status == planning::PlanStatus::invalid_goal) return r;
      // A time-bounded OMPL query can return its first, roundabout solution: through another
      // room when the roadmap had no poses in a door on the way (indoor.sdf showed a 21 m
      // drive to a viewpoint 2.4 m away). The Dijkstra's patch path is the shortest way there;
      // when OMPL's is much longer, its straight segments are tried first.
      if (r.status == planning::PlanStatus::exact &&
          r.length <= kDetourFactor * polyline_length(chain) + kDetourSlack)
        return r;
    } else {
      r.status = planning::PlanStatus::no_path;
      r.message = "no path from here";
    }
    planning::PlanResult f = straight_segments_along(pl, chain, yaw);
    if (f.status != planning::PlanStatus::exact) return r;
    if (r.status == planning::PlanStatus::exact && f.length >= r.length) return r;
    f.message =
        r.status == planning::PlanStatus::exact
            ? "OMPL's path " + std::to_string(r.length).substr(0, 5) +
                  " m; following the patch path"
            : std::string("OMPL: ") + planning::to_string(r.status) + "; following the patch path";
    return f;
  };
  planning::PlanResult first = from(start, true);
  if (first.status == planning::PlanStatus::exact ||
      first.status == planning::PlanStatus::invalid_goal)
    return first;
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const double res = pipeline.map().resolution();
  for (double d = res; d <= params.planner.footprint.length + 1e-9; d += res) {
    const Eigen::Vector3d ahead = start + d * heading;
    if (!pl.check_path({ahead, ahead + 0.01 * heading}, yaw).valid) continue;
    planning::PlanResult moved = from(ahead, false);
    if (moved.status != planning::PlanStatus::exact) continue;
    moved.waypoints.insert(moved.waypoints.begin(), start);
    moved.length += d;
    moved.message += (moved.message.empty() ? "" : "; ") + std::string("starts ") +
                     std::to_string(d).substr(0, 4) + " m ahead";
    return moved;
  }
  if (unchecked_turn && failures >= params.loop.max_failures_per_decision / 2) {
    // The robot stands there, so the map errs by at most a cell about the space around it; the
    // turn may still touch a wall, which ends the run as a collision.
    planning::PlanResult unchecked = pl.plan(start, goal);
    if (unchecked.status == planning::PlanStatus::exact) {
      unchecked.message = "recovery: the first turn is unchecked";
      return unchecked;
    }
  }
  return first;
}

planning::MlsPlanner& Explorer::Impl::close_planner_now() {
  if (!close_planner) {
    planning::PlannerParams pp = planner_params();
    pp.footprint.clearance = 0.0;
    close_planner =
        std::make_unique<planning::MlsPlanner>(pipeline.map(), pipeline.traversability(), pp);
    pipeline.attach(*close_planner);
  }
  return *close_planner;
}

void Explorer::Impl::drop_close_planner() {
  if (!close_planner) return;
  pipeline.detach(*close_planner);
  close_planner.reset();
}

planning::PlanResult Explorer::Impl::plan_goal(Goal& goal, const Eigen::Isometry3d& T,
                                               const std::vector<Eigen::Vector3d>& along,
                                               int failures) {
  const Eigen::Vector3d start = ground_point(T);
  const double yaw = detail::yaw_of(T);
  // With the clearance first; an unchecked first turn only after the planner without it found
  // no checked plan either.
  planning::PlanResult r =
      plan_to(*planner, start, yaw, goal.viewpoint, along, failures, !has_close_planner());
  goal.planner = planner.get();
  if (r.status == planning::PlanStatus::exact || !has_close_planner()) {
    drop_close_planner();
    return r;
  }
  planning::PlanResult close =
      plan_to(close_planner_now(), start, yaw, goal.viewpoint, along, failures, true);
  if (close.status != planning::PlanStatus::exact) return r;  // kept: the next goal may need it
  close.message =
      "without clearance (" + r.message + ")" + (close.message.empty() ? "" : "; " + close.message);
  goal.planner = close_planner.get();
  return close;
}

// No plan starts where the footprint does not fit (in a door the map's cells may make it touch
// the frame it passed within centimetres): the robot backs out along its own track, which is
// free since it drove there, to the nearest place with room to turn within
// LoopParams::back_out_distance.
bool Explorer::Impl::back_out() {
  const Eigen::Isometry3d T_map_odom = pipeline.T_map_odom();
  const Eigen::Vector3d down(0.0, 0.0, robot.model().ground_z());
  const double res = pipeline.map().resolution();
  std::vector<Eigen::Vector3d> route{robot.odometry().translation()};  // odometry frame
  double behind = 0.0;
  for (std::size_t i = track_odom.size(); i-- > 0;) {
    const Eigen::Vector3d from = route.back(), to = track_odom[i];
    const double len = (to - from).head<2>().norm();
    if (len < 1e-3) continue;
    // Facing as it drove: from the older point `to` towards `from`.
    const Eigen::Vector3d dir = (from - to) / len;
    const double yaw = std::atan2(dir.y(), dir.x());
    for (double s = res; s <= len + 1e-9; s += res) {
      if (behind + s > params.loop.back_out_distance) return false;
      const Eigen::Vector3d p = from - s * dir;
      if (!planner->can_stand(T_map_odom * p + down, yaw, true)) continue;
      route.push_back(p);
      double since_localize = 0.0;
      for (std::size_t k = 1; k < route.size(); ++k) {
        const robot::FollowResult f =
            robot.follow_segment(route[k].head<2>(), robot::Direction::backward);
        result.distance += f.distance;
        since_localize += f.distance;
        track_odometry();
        if (f.reason == robot::StopReason::fall) {
          ++result.falls;
          end("fall", "backing out: " + f.detail);
          return false;
        }
        if (f.reason == robot::StopReason::collision) {
          ++result.collisions;
          end("collision", "backing out: " + f.detail);
          return false;
        }
        if (f.reason != robot::StopReason::reached) return false;  // too steep: stays there
        // As on the way to a viewpoint (the route is in the odometry frame, which this leaves).
        const double every = params.loop.localize_interval;
        if (every > 0.0 && since_localize >= every - 1e-6) {
          localize();
          since_localize = 0.0;
        }
      }
      ++result.back_outs;
      return true;
    }
    behind += len;
    route.push_back(to);
  }
  return false;
}

}  // namespace strata::exploration
