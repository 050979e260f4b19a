#include <strata/planning/dijkstra.hpp>
#include <strata/planning/mls_planner.hpp>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <unordered_set>

#include "ompl_surface.hpp"
#include "reusable_lazy_prm.hpp"

namespace strata::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using detail::read_state;
using detail::SurfaceState;
using detail::write_state;

namespace {

constexpr double kSpaceMargin = 50.0;  // [m] room for the map to grow before the space is rebuilt
constexpr int kYawChoices = 16;

std::uint64_t cell_key(mapping::CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) | static_cast<std::uint32_t>(c.y);
}

std::string position_text(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  return buf;
}

}  // namespace

std::optional<PlannerType> parse_planner_type(const std::string& name) {
  if (name == "prmstar") return PlannerType::prmstar;
  if (name == "lazyprmstar") return PlannerType::lazyprmstar;
  if (name == "rrtstar") return PlannerType::rrtstar;
  return std::nullopt;
}

const char* to_string(PlannerType type) {
  switch (type) {
    case PlannerType::prmstar: return "prmstar";
    case PlannerType::lazyprmstar: return "lazyprmstar";
    case PlannerType::rrtstar: return "rrtstar";
  }
  return "?";
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::exact: return "exact";
    case PlanStatus::approximate: return "approximate";
    case PlanStatus::no_path: return "no path";
    case PlanStatus::timeout: return "timeout";
    case PlanStatus::invalid_start: return "invalid start";
    case PlanStatus::invalid_goal: return "invalid goal";
  }
  return "?";
}

std::string validate(const PlannerParams& p) {
  if (!(p.time_limit > 0.0) || !std::isfinite(p.time_limit)) return "time_limit must be > 0 s";
  const std::string cost = validate(p.cost);
  if (!cost.empty()) return cost;
  if (!(p.footprint.length > 0.0) || !(p.footprint.width > 0.0)) return "footprint must have a size > 0 m";
  return {};
}

struct MlsPlanner::Impl {
  const mapping::MlsMap& map;
  const mapping::TraversabilityMap& layer;
  PlannerParams params;
  Surface surface;
  std::shared_ptr<const detail::SamplingSet> sampling;
  ob::StateSpacePtr space;
  ob::SpaceInformationPtr si;
  std::shared_ptr<detail::StepCostObjective> objective;
  ob::PlannerPtr planner;
  std::shared_ptr<detail::ReusableLazyPrmStar> lazy;  // planner, when it is LazyPRM*
  bool planner_ready = false;

  Impl(const mapping::MlsMap& m, const mapping::TraversabilityMap& l, const PlannerParams& p)
      : map(m), layer(l), params(p) {
    surface.map = &map;
    surface.traversability = &layer;
    surface.cost = params.cost;
    surface.footprint = params.footprint;
    surface.level_tolerance = map.params().max_neighbour_dz;
    rebuild_graph();
    build_space();
  }

  const PatchGraph& graph() const { return *sampling->graph; }

  void rebuild_graph() {
    auto set = std::make_shared<detail::SamplingSet>();
    set->graph = std::make_shared<PatchGraph>(build_patch_graph(map, layer, params.cost));
    for (std::uint32_t i = 0; i < set->graph->nodes(); ++i) {
      if (set->graph->traversability[i] > 0.0f) set->traversable.push_back(i);
    }
    sampling = std::move(set);
  }

  void build_space() {
    space = detail::make_surface_space(map, kSpaceMargin);
    const std::uint32_t seed = params.seed;
    space->setStateSamplerAllocator([this, seed](const ob::StateSpace* s) {
      return std::make_shared<detail::TraversableSampler>(s, &sampling, seed);
    });
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<detail::SurfaceValidityChecker>(si, surface));
    si->setMotionValidator(std::make_shared<detail::SurfaceMotionValidator>(si, surface));
    si->setup();
    objective = std::make_shared<detail::StepCostObjective>(si, surface);
    make_planner();
  }

  void make_planner() {
    lazy.reset();
    switch (params.type) {
      case PlannerType::prmstar: planner = std::make_shared<og::PRMstar>(si); break;
      case PlannerType::rrtstar: planner = std::make_shared<og::RRTstar>(si); break;
      case PlannerType::lazyprmstar:
        lazy = std::make_shared<detail::ReusableLazyPrmStar>(si);
        planner = lazy;
        break;
    }
    planner_ready = false;
  }

  // A problem definition whose objective is paper eq. (1); start and goal set by the caller.
  ob::ProblemDefinitionPtr problem() const {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setOptimizationObjective(objective);
    return pdef;
  }

  void ensure_ready(const ob::ProblemDefinitionPtr& pdef) {
    planner->setProblemDefinition(pdef);
    if (!planner_ready) {
      planner->setup();
      planner_ready = true;
    }
  }

  // A yaw at which the footprint fits at a position, trying `preferred` first.
  std::optional<double> fitting_yaw(const mapping::PatchRef& ref, double x, double y, double preferred) const {
    for (int k = 0; k < kYawChoices; ++k) {
      const double yaw = std::remainder(preferred + 2.0 * M_PI * k / kYawChoices, 2.0 * M_PI);
      if (footprint_clear(surface, ref, x, y, yaw)) return yaw;
    }
    return std::nullopt;
  }

  mapping::PatchRef locate(const Eigen::Vector3d& p, const char* what) const {
    const auto ref = patch_near(surface, p.x(), p.y(), p.z());
    if (!ref) {
      throw std::invalid_argument(std::string("plan: ") + what + " " + position_text(p) +
                                  " is on no patch of the map");
    }
    return *ref;
  }

  // Waypoints snapped to the patch tops the walk stands on, with the path's cost and length.
  void describe(const og::PathGeometric& path, PlanResult& r) const {
    r.waypoints.clear();
    r.cost = 0.0;
    r.length = 0.0;
    SurfaceState a = read_state(path.getState(0));
    auto ref = patch_near(surface, a.x, a.y, a.z);
    r.waypoints.emplace_back(a.x, a.y, map.patches(ref->cell)[ref->index].mean);
    for (std::size_t i = 1; i < path.getStateCount(); ++i) {
      const SurfaceState b = read_state(path.getState(i));
      const WalkResult w = walk_segment(surface, *ref, {a.x, a.y}, {b.x, b.y}, a.yaw, b.yaw, false);
      r.cost += w.cost;
      r.length += w.length;
      ref = w.end;
      r.waypoints.emplace_back(b.x, b.y, map.patches(ref->cell)[ref->index].mean);
      a = b;
    }
  }

  bool path_valid(const og::PathGeometric& path) const {
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      if (!si->checkMotion(path.getState(i), path.getState(i + 1))) return false;
    }
    return true;
  }

  double path_cost(const og::PathGeometric& path) const {
    double c = 0.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      c += objective->motionCost(path.getState(i), path.getState(i + 1)).value();
    }
    return c;
  }

  // Shortcuts that stay valid and do not raise the cost.
  void simplify(og::PathGeometric& path, const ob::ProblemDefinitionPtr& pdef) const {
    og::PathSimplifier simplifier(si, pdef->getGoal(), objective);
    for (int round = 0; round < 3; ++round) {
      og::PathGeometric trial(path);
      simplifier.reduceVertices(trial);
      simplifier.shortcutPath(trial);
      if (!path_valid(trial) || path_cost(trial) > path_cost(path)) break;
      const bool changed = trial.getStateCount() != path.getStateCount();
      path = trial;
      if (!changed) break;
    }
  }
};

MlsPlanner::MlsPlanner(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
                       const PlannerParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("MlsPlanner: " + problem);
  // OMPL logs to the console by default; library code does not print (one global switch).
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  impl_ = std::make_unique<Impl>(map, layer, params);
}

MlsPlanner::~MlsPlanner() = default;

double MlsPlanner::dijkstra_cost(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const {
  const auto s = patch_near(impl_->surface, start.x(), start.y(), start.z());
  const auto g = patch_near(impl_->surface, goal.x(), goal.y(), goal.z());
  if (!s || !g) return DijkstraResult::kUnreachable;
  const PatchGraph& graph = impl_->graph();
  const auto sn = graph.node(*s, impl_->map.tile_log2());
  const auto gn = graph.node(*g, impl_->map.tile_log2());
  if (!sn || !gn) return DijkstraResult::kUnreachable;
  return astar(graph, *sn, *gn).cost;
}

PlanResult MlsPlanner::plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  Impl& m = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r;
  auto done = [&](PlanStatus status, std::string message) {
    r.status = status;
    r.message = std::move(message);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  const mapping::PatchRef sref = m.locate(start, "start");
  const mapping::PatchRef gref = m.locate(goal, "goal");
  const PatchGraph& graph = m.graph();
  const std::uint32_t sn = *graph.node(sref, m.map.tile_log2());
  const std::uint32_t gn = *graph.node(gref, m.map.tile_log2());
  if (graph.traversability[sn] <= 0.0f) return done(PlanStatus::invalid_start, "the start patch is not traversable");
  // The exact optimum, and with it an exact answer to "is there a path at all".
  if (m.params.exact_reference) r.dijkstra_cost = astar(graph, sn, gn).cost;
  if (graph.traversability[gn] <= 0.0f) return done(PlanStatus::invalid_goal, "the goal patch is not traversable");
  const double heading = std::atan2(goal.y() - start.y(), goal.x() - start.x());
  const auto syaw = m.fitting_yaw(sref, start.x(), start.y(), heading);
  if (!syaw) return done(PlanStatus::invalid_start, "the robot's footprint does not fit at the start");
  const auto gyaw = m.fitting_yaw(gref, goal.x(), goal.y(), heading);
  if (!gyaw) return done(PlanStatus::invalid_goal, "the robot's footprint does not fit at the goal");

  const bool unreachable = m.params.exact_reference ? !(r.dijkstra_cost < DijkstraResult::kUnreachable)
                                                    : graph.component[sn] != graph.component[gn];
  if (unreachable) {
    return done(PlanStatus::no_path, "the goal is not reachable from the start over traversable patches");
  }

  ob::ScopedState<> s(m.space), g(m.space);
  write_state(s.get(), {start.x(), start.y(), *syaw, m.map.patches(sref.cell)[sref.index].mean});
  write_state(g.get(), {goal.x(), goal.y(), *gyaw, m.map.patches(gref.cell)[gref.index].mean});
  auto pdef = m.problem();
  pdef->setStartAndGoalStates(s, g, 1e-6);
  if (!m.params.exact_reference) {
    m.objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));  // first solution
  } else if (m.params.cost_tolerance >= 0.0) {
    m.objective->setCostThreshold(ob::Cost(r.dijkstra_cost * (1.0 + m.params.cost_tolerance)));
  } else {
    m.objective->setCostThreshold(ob::Cost(0.0));  // never satisfied: use the whole time
  }
  m.ensure_ready(pdef);
  const ob::PlannerStatus status = m.planner->solve(ob::timedPlannerTerminationCondition(m.params.time_limit));
  const bool have_path = status == ob::PlannerStatus::EXACT_SOLUTION ||
                         status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
  PlanStatus result = PlanStatus::timeout;
  std::string message = "no path found within " + std::to_string(m.params.time_limit) + " s";
  if (have_path) {
    auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
    og::PathGeometric p(*path);
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && !pdef->hasApproximateSolution();
    if (exact && m.params.simplify) m.simplify(p, pdef);
    if (exact && !m.path_valid(p)) {
      message = "the planner returned a path that does not validate";
    } else {
      m.describe(p, r);
      result = exact ? PlanStatus::exact : PlanStatus::approximate;
      message = exact ? "" : "the path ends short of the goal";
    }
  }
  if (m.params.type == PlannerType::rrtstar) {
    m.planner->clear();
  } else {
    m.planner->clearQuery();  // keep the roadmap for the next query
  }
  return done(result, message);
}

void MlsPlanner::build_roadmap(double seconds) {
  Impl& m = *impl_;
  if (m.params.type == PlannerType::rrtstar) return;
  auto pdef = m.problem();
  m.ensure_ready(pdef);
  const auto ptc = ob::timedPlannerTerminationCondition(seconds);
  if (m.lazy) {
    m.lazy->grow(ptc);
  } else {
    std::static_pointer_cast<og::PRMstar>(m.planner)->growRoadmap(ptc);
  }
}

std::size_t MlsPlanner::roadmap_vertices() const {
  const Impl& m = *impl_;
  if (m.lazy) return m.lazy->vertex_count();
  if (m.params.type == PlannerType::prmstar) return std::static_pointer_cast<og::PRMstar>(m.planner)->milestoneCount();
  return 0;
}

void MlsPlanner::map_changed(const std::vector<mapping::CellIndex>& cells) {
  Impl& m = *impl_;
  m.rebuild_graph();
  // A map grown past the state space's bounds needs a new space (and a new roadmap).
  const auto* plane = m.space->as<ob::CompoundStateSpace>()->getSubspace(0)->as<ob::SE2StateSpace>();
  const ob::RealVectorBounds& bounds = plane->getBounds();
  const auto tb = m.map.tile_bounds();
  const double s = m.map.tile_size() * m.map.resolution();
  if (tb && (tb->min.x * s < bounds.low[0] || (tb->max.x + 1) * s > bounds.high[0] ||
             tb->min.y * s < bounds.low[1] || (tb->max.y + 1) * s > bounds.high[1])) {
    m.build_space();
    return;
  }
  if (!m.lazy) {
    m.make_planner();  // PRM* checked its edges when it built them: start afresh
    return;
  }
  if (!m.planner_ready || cells.empty()) return;
  // Cells whose change can reach a vertex or an edge: traversability moves K + 1 cells, the
  // footprint reaches half its diagonal.
  mapping::TraversabilityParams tp;
  tp.robot_radius = 0.5 * m.params.footprint.width;
  const int margin = propagation_iterations(tp, m.map.resolution()) + 2 +
                     static_cast<int>(std::ceil(0.5 * std::hypot(m.params.footprint.length, m.params.footprint.width) /
                                                m.map.resolution()));
  std::unordered_set<std::uint64_t> near;
  for (const mapping::CellIndex c : cells) {
    for (int dy = -margin; dy <= margin; ++dy) {
      for (int dx = -margin; dx <= margin; ++dx) near.insert(cell_key({c.x + dx, c.y + dy}));
    }
  }
  auto affected_at = [&](double x, double y) { return near.count(cell_key(m.map.cell_at(x, y))) > 0; };
  m.lazy->invalidate(
      [&](const ob::State* st) {
        const SurfaceState v = read_state(st);
        return affected_at(v.x, v.y);
      },
      [&](const ob::State* a, const ob::State* b) {
        const SurfaceState u = read_state(a), v = read_state(b);
        const mapping::CellIndex cu = m.map.cell_at(u.x, u.y), cv = m.map.cell_at(v.x, v.y);
        const int n = std::max(1, std::max(std::abs(cv.x - cu.x), std::abs(cv.y - cu.y)));
        for (int k = 0; k <= n; ++k) {
          const double f = static_cast<double>(k) / n;
          if (affected_at(u.x + f * (v.x - u.x), u.y + f * (v.y - u.y))) return true;
        }
        return false;
      });
}

PathCheck MlsPlanner::check_path(const std::vector<Eigen::Vector3d>& waypoints) const {
  const Impl& m = *impl_;
  PathCheck check;
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const Eigen::Vector3d& a = waypoints[i];
    const Eigen::Vector3d& b = waypoints[i + 1];
    const auto from = patch_near(m.surface, a.x(), a.y(), a.z());
    const auto to = patch_near(m.surface, b.x(), b.y(), b.z());
    std::string reason;
    if (!from || !to) {
      reason = "a waypoint is on no patch any more";
    } else {
      const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
      const WalkResult w = walk_segment(m.surface, *from, a.head<2>(), b.head<2>(), yaw, yaw, false);
      if (!w.valid) {
        reason = w.reason;
      } else if (!(w.end == *to)) {
        reason = "the segment ends on another level";
      } else if (traversability(m.surface, *from) <= 0.0f) {
        reason = "a waypoint is not traversable any more";
      }
    }
    if (!reason.empty()) {
      check.valid = false;
      check.first_invalid_segment = static_cast<int>(i);
      check.reason = reason;
      return check;
    }
  }
  return check;
}

}  // namespace strata::planning
