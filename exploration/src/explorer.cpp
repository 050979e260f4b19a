#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <strata/exploration/explorer.hpp>
#include <strata/exploration/scan_rays.hpp>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/raycast_grid.hpp>

#include "explorer_impl.hpp"
#include "follow_path.hpp"

namespace strata::exploration {
namespace {

// What the pipeline gets of a robot's scan: its points (and `extra` ones, sensor frame),
// odometry, mount and stamp.
estimation::ScanInput scan_input(const robot::RobotScan& rs, std::string name,
                                 const std::vector<Eigen::Vector3f>& extra = {}) {
  estimation::ScanInput in;
  in.points_sensor.reserve(rs.scan.points.size() + extra.size());
  in.points_sensor.assign(rs.scan.points.begin(), rs.scan.points.end());
  in.points_sensor.insert(in.points_sensor.end(), extra.begin(), extra.end());
  in.T_odom_base = rs.T_odom_base;
  in.T_base_sensor = rs.T_base_sensor;
  in.stamp = rs.scan.stamp;
  in.name = std::move(name);
  return in;
}

}  // namespace

using detail::Clock;
using detail::kDetourFactor;
using detail::kDetourSlack;
using detail::seconds_since;
using detail::yaw_of;

Explorer::Impl::Impl(robot::Robot& r, const ExplorerParams& p)
    : robot(r),
      params(p),
      pipeline(p.pipeline),
      layer(p.exploration.frontier),
      selector(r.model(), p.exploration) {
  const robot::RobotModel& model = r.model();
  const double res = p.pipeline.map.resolution;
  const planning::Footprint& f = p.planner.footprint;
  // Only what the robot stands on, and around it what the map holds already (scan()).
  double radius = p.loop.stand_radius;
  if (radius > 0.0) {
    stand_points = ground_disc(model, radius, res);
  } else {
    stand_points = ground_under_footprint(model, f, res);
    rim_points = ground_around_footprint(model, f, res);
    radius = turning_reach(f, res);
  }
  // Where the lowest laser line first meets level ground around the robot; before the first
  // scan nothing closer was ever seen.
  const double tilt = std::abs(std::min(p.exploration.scan_pattern.tilt_min, -1e-3));
  const double blind = std::min(sensor_height(model) / std::tan(tilt), 3.0) + 2.0 * res;
  start_points = ground_disc(model, std::max(radius, blind), res);
  line_pattern = p.exploration.scan_pattern;
  line_pattern.pan_count = 1;
  line_pattern.tilt_min = line_pattern.tilt_max = 0.0;
}

void Explorer::Impl::localize() {
  const robot::RobotScan line = robot.take_scan(line_pattern);  // the robot's time, not the loop's
  const auto t0 = Clock::now();
  const estimation::ScanInput in = scan_input(line, "line" + std::to_string(result.localizations));
  const estimation::LocalizeReport r = pipeline.localize(in);
  ++result.localizations;
  if (r.applied) ++result.localizations_applied;
  result.compute_seconds += seconds_since(t0);
  if (on_localize) on_localize({&r, &in});
}

void Explorer::Impl::scan(bool at_viewpoint) {
  const robot::RobotScan taken = robot.take_scan(params.exploration.scan_pattern);  // as above
  const auto t0 = Clock::now();
  std::vector<Eigen::Vector3f> ground = result.scans == 0 ? start_points : stand_points;
  if (result.scans > 0) {
    const std::vector<Eigen::Vector3f> rim =
        over_mapped_ground(pipeline.map(), T_map_base() * taken.T_base_sensor, rim_points,
                           params.pipeline.traversability.max_step);
    ground.insert(ground.end(), rim.begin(), rim.end());
  }
  const estimation::ScanInput in = scan_input(taken, "scan" + std::to_string(result.scans), ground);
  const estimation::ScanReport report = pipeline.add_scan(in);
  if (!planner) {  // the first scan: the map now has ground to plan on
    planner = std::make_unique<planning::MlsPlanner>(pipeline.map(), pipeline.traversability(),
                                                     planner_params());
    pipeline.attach(layer);
    pipeline.attach(*planner);
    const double h = selector.sensor_height();
    // As plan() judges the goal (headings tried from the one the robot arrives with), and
    // with room to turn: a viewpoint where the robot fits only as it arrived leaves it stuck
    // once the scan taken there shows the walls a few centimetres closer.
    selector.set_admissible([this, h](const Candidate& c) {
      const Eigen::Vector3d from = ground_point(T_map_base());
      const Eigen::Vector3d at = c.sensor - Eigen::Vector3d(0.0, 0.0, h);
      return planner->can_stand(at, std::atan2(at.y() - from.y(), at.x() - from.x()), true);
    });
  }
  result.compute_seconds += seconds_since(t0);
  result.scan_positions.push_back(ground_point(report.T_map_base));
  ++result.scans;
  if (on_scan) {
    ScanEvent e;
    e.scan = result.scans - 1;
    e.time = robot.time();
    e.distance = result.distance;
    e.viewpoints = result.viewpoints;
    e.at_viewpoint = at_viewpoint;
    e.report = &report;
    e.input = &in;
    on_scan(e);
  }
}

std::optional<Explorer::Impl::Goal> Explorer::Impl::decide(int& failures) {
  while (true) {
    if (stop_requested && stop_requested()) {
      end("interrupted");
      return std::nullopt;
    }
    if (result.decisions >= params.loop.max_decisions) {
      end("max decisions");
      return std::nullopt;
    }
    const auto t0 = Clock::now();
    std::vector<ViewpointSelector::Exclusion> discs;
    for (const Eigen::Vector3d& p : result.scan_positions)
      discs.push_back({p, params.loop.blocked_radius});
    for (const Eigen::Vector3d& p : failed) discs.push_back({p, params.loop.failed_radius});
    selector.exclude_near(std::move(discs));
    const Eigen::Isometry3d T = T_map_base();
    const Decision d =
        selector.decide(pipeline.map(), layer, pipeline.traversability(), T,
                        static_cast<std::uint64_t>(result.decisions), &planner->graph());
    DecisionEvent e;
    e.decision = result.decisions++;
    e.scan = result.scans - 1;
    e.decision_data = &d;
    std::optional<Goal> goal;
    bool blocked_start = false;
    if (d.chosen) {
      const Candidate& c = *d.best();
      Goal g;
      g.viewpoint = c.sensor - Eigen::Vector3d(0.0, 0.0, selector.sensor_height());
      g.yaw = yaw_of(d.T_world_goal);
      g.gain = d.evaluated[*d.chosen].gain;
      e.viewpoint = g.viewpoint;
      std::vector<Eigen::Vector3d> along;  // the Dijkstra's patch path
      for (const mapping::PatchRef& ref : d.path) {
        const Eigen::Vector2d xy = pipeline.map().cell_center(ref.cell);
        along.emplace_back(xy.x(), xy.y(), pipeline.map().patches(ref.cell)[ref.index].mean);
      }
      along.push_back(g.viewpoint);
      e.plan = plan_goal(g, T, along, failures);
      const bool ok = e.plan.status == planning::PlanStatus::exact;
      if (ok) {
        g.waypoints = e.plan.waypoints;
        goal = g;
      } else if (e.plan.status == planning::PlanStatus::invalid_start) {
        blocked_start = true;  // the start's fault, not the viewpoint's: keep its neighbours
        ++failures;
      } else {
        // Candidates near one that no path reaches share its obstacle: leave them all out.
        failed.push_back(g.viewpoint);
        ++failures;
      }
    }
    e.seconds = seconds_since(t0);
    result.compute_seconds += e.seconds;
    result.decision_seconds.push_back(e.seconds);
    if (on_decision) on_decision(e);
    if (!d.start) {  // no candidates either, but not because nothing is left to learn
      end("stuck", "no traversable ground within " +
                       mapping::value_text(params.exploration.travel.start_search_radius) +
                       " m of the robot's estimate");
      return std::nullopt;
    }
    if (!d.chosen) {
      end("no candidates");
      return std::nullopt;
    }
    if (goal) {
      result.viewpoints_chosen.push_back(goal->viewpoint);
      return goal;
    }
    if (blocked_start && backouts < params.loop.max_back_outs) {
      ++backouts;
      if (back_out()) continue;
      if (!result.terminated_reason.empty()) return std::nullopt;  // it hit something
    }
    if (failures >= params.loop.max_failures_per_decision) {
      end("stuck", "no path to " + std::to_string(failures) + " viewpoints in a row, " +
                       std::to_string(d.candidates.candidates.size()) + " candidates left");
      return std::nullopt;
    }
  }
}

bool Explorer::Impl::scan_due(double since_scan) const {
  const std::optional<mapping::PatchRef> here = planner->patch_at(ground_point(T_map_base()));
  const std::optional<PatchState> s = here ? layer.state(*here) : std::nullopt;
  const bool explored = s && *s == PatchState::explored;
  const double interval = explored ? params.loop.explored_scan_interval : params.loop.scan_interval;
  if (!(interval > 0.0 && since_scan >= interval - 1e-6)) return false;
  // Not in a door: a scan may change the plan, and from where the robot cannot turn no new
  // plan can start. The scan waits for the next stretch with room to turn.
  return planner->can_stand(ground_point(T_map_base()), 0.0, true);
}

bool Explorer::Impl::still_useful(const Goal& goal) {
  const std::optional<mapping::PatchRef> ref = planner->patch_at(goal.viewpoint);
  if (!ref) return false;
  const mapping::RaycastGrid grid(pipeline.map());
  const auto g = selector.gain_at(grid, *ref, goal.yaw);
  return g && g->gain >= params.loop.useless_gain_ratio * goal.gain;
}

bool Explorer::Impl::drive(Goal& goal) {
  double since_scan = 0.0, since_localize = 0.0;
  std::size_t next = 1;  // waypoint driven to
  const double piece = 0.5;
  const double localize_every = params.loop.localize_interval;
  // The way left must get shorter from scan to scan (LoopParams::max_stalls): a replanned
  // route back to where the robot scanned before (a time-bounded OMPL query's detour to a place
  // where it can turn, short enough to pass as no detour) would come back after every scan.
  Progress progress{polyline_length(goal.waypoints), 0};
  while (next < goal.waypoints.size()) {
    if (stop_requested && stop_requested()) {
      interrupted = true;
      return false;
    }
    const Eigen::Isometry3d T = T_map_base();
    const Eigen::Vector3d here = ground_point(T);
    const Eigen::Vector3d target = goal.waypoints[next];
    const double left = (target - here).head<2>().norm();
    double step = left;
    // Steps end where a scan may fall due: at the shorter of the two intervals in use
    // (scan_due() picks the one for the ground the robot stands on).
    double interval = params.loop.scan_interval;
    const double explored_interval = params.loop.explored_scan_interval;
    if (explored_interval > 0.0 && (interval <= 0.0 || explored_interval < interval))
      interval = explored_interval;
    if (interval > 0.0) step = std::min(left, std::max(interval - since_scan, piece));
    if (localize_every > 0.0) step = std::min(step, std::max(localize_every - since_localize, 0.1));
    Eigen::Vector3d to = target;
    if (step < left - 1e-6) to = here + (target - here) * (step / left);
    // Odometry frame goal: the pipeline's latest correction maps it.
    const Eigen::Vector3d to_odom = pipeline.T_map_odom().inverse() * to;
    const robot::FollowResult f = robot.follow_segment(to_odom.head<2>());
    result.distance += f.distance;
    since_scan += f.distance;
    since_localize += f.distance;
    track_odometry();
    if (f.reason == robot::StopReason::fall) {
      ++result.falls;
      end("fall", f.detail);
      return false;
    }
    if (f.reason == robot::StopReason::collision) {
      ++result.collisions;
      end("collision", f.detail);
      return false;
    }
    if (f.reason == robot::StopReason::too_steep) {
      failed.push_back(goal.viewpoint);
      if (result.scans >= params.loop.max_scans) {
        end("max scans");
        return false;
      }
      scan(false);
      return false;
    }
    if (step >= left - 1e-6) ++next;
    if (next >= goal.waypoints.size()) break;
    if (!scan_due(since_scan)) {
      if (localize_every > 0.0 && since_localize >= localize_every - 1e-6) {
        localize();
        since_localize = 0.0;
      }
      continue;
    }
    since_localize = 0.0;
    if (result.scans >= params.loop.max_scans) {
      end("max scans");
      return false;
    }
    scan(false);
    since_scan = 0.0;
    const auto t0 = Clock::now();
    const bool keep = keep_after_scan(goal, next, progress);
    result.compute_seconds += seconds_since(t0);
    if (!keep) return false;  // choose anew
  }
  return true;
}

bool Explorer::Impl::keep_after_scan(Goal& goal, std::size_t& next, Progress& progress) {
  if (!still_useful(goal)) return false;
  // The path from here on, re-validated against the map the scan changed.
  std::vector<Eigen::Vector3d> rest{ground_point(T_map_base())};
  rest.insert(rest.end(), goal.waypoints.begin() + static_cast<std::ptrdiff_t>(next),
              goal.waypoints.end());
  const planning::Revalidation r = goal.planner->revalidate(rest, yaw_of(T_map_base()));
  if (r.replanned) ++result.replans;
  if (r.plan.status != planning::PlanStatus::exact) return false;
  // A replanned detour: deciding anew plans along the Dijkstra's path instead.
  if (r.replanned && r.plan.length > kDetourFactor * polyline_length(rest) + kDetourSlack)
    return false;
  goal.waypoints = r.plan.waypoints;
  next = 1;
  const double way_left = polyline_length(goal.waypoints);
  if (way_left < progress.best_left - params.loop.min_progress) {
    progress.best_left = way_left;
    progress.stalls = 0;
  } else if (params.loop.max_stalls > 0 && ++progress.stalls >= params.loop.max_stalls) {
    ++result.stalled_goals;
    failed.push_back(goal.viewpoint);
    return false;
  }
  return true;
}

Explorer::Explorer(robot::Robot& robot, const ExplorerParams& params) : params_(params) {
  const std::string problem = validate(params_);
  if (!problem.empty()) throw std::invalid_argument("Explorer: " + problem);
  impl_ = std::make_unique<Impl>(robot, params_);
}

Explorer::~Explorer() = default;

const estimation::MappingPipeline& Explorer::pipeline() const { return impl_->pipeline; }
const ExplorationLayer& Explorer::layer() const { return impl_->layer; }
const planning::MlsPlanner& Explorer::planner() const {
  if (!impl_->planner) throw std::logic_error("Explorer::planner: no scan was taken yet");
  return *impl_->planner;
}
Eigen::Isometry3d Explorer::T_map_base() const { return impl_->T_map_base(); }

ExplorationResult Explorer::run() {
  Impl& m = *impl_;
  // A second run would start from the first one's map and layers with the counts reset, and
  // ground the new first scan on the old pose.
  if (m.ran) throw std::logic_error("Explorer::run: this Explorer has explored; make a new one");
  m.ran = true;
  m.on_scan = on_scan;
  m.on_decision = on_decision;
  m.on_localize = on_localize;
  m.stop_requested = stop_requested;
  m.result = {};
  m.track_odometry();
  m.scan(true);
  if (!m.planner->patch_at(m.ground_point(m.T_map_base()))) {
    throw std::runtime_error(
        "Explorer: the robot does not stand on mapped ground after its first scan");
  }
  int failures = 0;
  try {
    while (m.result.terminated_reason.empty()) {
      if (m.result.scans >= params_.loop.max_scans) {
        m.end("max scans");
        break;
      }
      std::optional<Impl::Goal> goal = m.decide(failures);
      if (!goal) break;
      const bool reached = m.drive(*goal);
      if (!m.result.terminated_reason.empty()) break;
      if (m.interrupted) {
        m.end("interrupted");
        break;
      }
      if (!reached) continue;  // a scan on the way made the goal useless or unreachable
      failures = 0;
      m.backouts = 0;
      ++m.result.viewpoints;
      if (m.result.scans >= params_.loop.max_scans) {
        m.end("max scans");
        break;
      }
      m.scan(true);
    }
  } catch (const std::runtime_error& e) {
    // The robot stopped answering (a driver, a topic, the simulator) or a step of the loop
    // failed: what was explored until then is still the caller's to write.
    m.end("robot error", e.what());
  }
  m.result.tilt_disagreements = static_cast<int>(m.pipeline.counts().tilt_disagreements);
  m.result.turned_registrations = static_cast<int>(m.pipeline.counts().turned_registrations);
  m.result.held_registrations = static_cast<int>(m.pipeline.counts().held_registrations);
  return m.result;
}

}  // namespace strata::exploration
