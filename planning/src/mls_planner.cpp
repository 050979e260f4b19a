#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/planning/mls_planner.hpp>

#include "planner_impl.hpp"

namespace strata::planning {

using detail::read_state;
using detail::SurfaceState;
using detail::write_state;

namespace {

constexpr double kSpaceMargin = 50.0;  // [m] room for the map to grow before the space is rebuilt
constexpr int kYawChoices = 16;

using mapping::position_text;

// A NaN or a position beyond the map's range is a caller's error, not a planning outcome.
void check_position(const mapping::MlsMap& map, const Eigen::Vector3d& p, const char* what,
                    const char* context) {
  mapping::check_in_range(map, p, what, context);
}

void check_yaw(std::optional<double> yaw, const char* context) {
  if (yaw && !std::isfinite(*yaw))
    throw std::invalid_argument(std::string(context) + ": start_yaw is not finite");
}

// Sets `ref` to `value` for a scope and restores it when the scope ends, an exception included:
// a planner left with the simplification margin in its footprint, or with a query's ends still
// active, would judge every later query wrongly.
template <class T>
class ScopedValue {
 public:
  ScopedValue(T& ref, T value) : ref_(ref), saved_(ref) { ref_ = value; }
  ~ScopedValue() { ref_ = saved_; }
  ScopedValue(const ScopedValue&) = delete;
  ScopedValue& operator=(const ScopedValue&) = delete;

 private:
  T& ref_;
  T saved_;
};

}  // namespace

std::optional<PlannerType> parse_planner_type(const std::string& name) {
  if (name == "prmstar") return PlannerType::prmstar;
  if (name == "lazyprmstar") return PlannerType::lazyprmstar;
  if (name == "rrtstar") return PlannerType::rrtstar;
  return std::nullopt;
}

const char* to_string(PlannerType type) {
  switch (type) {
    case PlannerType::prmstar:
      return "prmstar";
    case PlannerType::lazyprmstar:
      return "lazyprmstar";
    case PlannerType::rrtstar:
      return "rrtstar";
  }
  return "?";
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::exact:
      return "exact";
    case PlanStatus::approximate:
      return "approximate";
    case PlanStatus::no_path:
      return "no path";
    case PlanStatus::timeout:
      return "timeout";
    case PlanStatus::invalid_start:
      return "invalid start";
    case PlanStatus::invalid_goal:
      return "invalid goal";
  }
  return "?";
}

std::string validate(const PlannerParams& p) {
  // An hour is far beyond any query that finds a path at all; 1e300 s ran until killed.
  if (!(p.time_limit > 0.0) || !(p.time_limit <= 3600.0)) {
    return "time_limit must be in (0, 3600] s, got " + mapping::value_text(p.time_limit);
  }
  if (!(p.roadmap_density >= 0.0) || !std::isfinite(p.roadmap_density)) {
    return "roadmap_density must be >= 0 vertices/m^2, got " + std::to_string(p.roadmap_density);
  }
  const std::string cost = validate(p.cost);
  if (!cost.empty()) return cost;
  if (!(p.footprint.length > 0.0) || !(p.footprint.width > 0.0)) {
    return "footprint must have a size > 0 m, got " + std::to_string(p.footprint.length) + " x " +
           std::to_string(p.footprint.width);
  }
  if (!(p.footprint.clearance >= 0.0) || !std::isfinite(p.footprint.clearance)) {
    return "footprint.clearance must be >= 0 m, got " + std::to_string(p.footprint.clearance);
  }
  if (!(p.simplify_margin >= 0.0) || !std::isfinite(p.simplify_margin)) {
    return "simplify_margin must be >= 0 m, got " + std::to_string(p.simplify_margin);
  }
  return mapping::validate(p.traversability);
}

MlsPlanner::Impl::Impl(const mapping::MlsMap& m, const mapping::TraversabilityMap& l,
                       const PlannerParams& p)
    : map(m), layer(l), params(p) {
  surface.map = &map;
  surface.traversability = &layer;
  surface.cost = params.cost;
  surface.footprint = params.footprint;
  surface.level_tolerance = map.params().max_neighbour_dz;
  graph = std::make_unique<PatchGraph>();
  recompute();
}

void MlsPlanner::Impl::ensure_current() {
  if (layer.revision != map.revision()) {
    throw std::logic_error("MlsPlanner: the traversability layer reflects map revision " +
                           std::to_string(layer.revision) + ", the map is at " +
                           std::to_string(map.revision()) + "; update it first");
  }
  if (revision != map.revision()) recompute();  // missed changes: no delta to follow
}

void MlsPlanner::Impl::recompute() {
  *graph = build_patch_graph(map, layer, params.cost);
  revision = map.revision();
  build_space();
  grow_to_density();
}

void MlsPlanner::Impl::build_space() {
  space = detail::make_surface_space(map, kSpaceMargin);
  const std::uint32_t seed = params.seed;
  const PatchGraph* g = graph.get();
  const Surface* surf = &surface;
  space->setStateSamplerAllocator([g, surf, seed](const ob::StateSpace* s) {
    return std::make_shared<detail::TraversableSampler>(s, g, surf, seed);
  });
  si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<detail::SurfaceValidityChecker>(si, surface, ends));
  si->setMotionValidator(std::make_shared<detail::SurfaceMotionValidator>(si, surface, ends));
  si->setup();
  objective = std::make_shared<detail::StepCostObjective>(si, surface);
  make_planner();
}

void MlsPlanner::Impl::make_planner() {
  lazy.reset();
  switch (params.type) {
    case PlannerType::prmstar:
      planner = std::make_shared<og::PRMstar>(si);
      break;
    case PlannerType::rrtstar:
      planner = std::make_shared<og::RRTstar>(si);
      break;
    case PlannerType::lazyprmstar: {
      lazy = std::make_shared<detail::ReusableLazyPrmStar>(si, params.roadmap_neighbours);
      // Edges that cannot be walked at all (a level jump, a step, an obstacle on the line) are
      // never added: only the footprint is checked lazily.
      const std::shared_ptr<detail::StepCostObjective> opt = objective;
      const detail::ReusableLazyPrmStar* prm = lazy.get();
      lazy->setConnectionFilter(
          [opt, prm](const og::LazyPRM::Vertex& a, const og::LazyPRM::Vertex& b) {
            return opt->walkable(prm->state_of(a), prm->state_of(b));
          });
      const detail::QueryEnds* e = &ends;
      lazy->set_goal_test([e](const ob::State* st) { return e->is_goal(detail::read_state(st)); });
      planner = lazy;
      break;
    }
  }
  planner_ready = false;
  roadmap_changes.clear();  // a new roadmap
}

ob::ProblemDefinitionPtr MlsPlanner::Impl::problem() const {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setOptimizationObjective(objective);
  return pdef;
}

void MlsPlanner::Impl::ensure_ready(const ob::ProblemDefinitionPtr& pdef) {
  planner->setProblemDefinition(pdef);
  if (!planner_ready) {
    planner->setup();
    planner_ready = true;
  }
}

void MlsPlanner::Impl::grow_to_density() {
  if (params.type == PlannerType::rrtstar || graph->traversable_nodes == 0) return;
  const double area =
      static_cast<double>(graph->traversable_nodes) * map.resolution() * map.resolution();
  const auto target = std::max(params.roadmap_min_vertices,
                               static_cast<std::size_t>(params.roadmap_density * area));
  auto pdef = problem();
  ensure_ready(pdef);
  // Bounded in time too: where few samples are valid, PRM* could take long to reach the count.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  auto count = [this] {
    return lazy ? lazy->vertex_count()
                : std::static_pointer_cast<og::PRMstar>(planner)->milestoneCount();
  };
  const ob::PlannerTerminationCondition ptc(
      [&] { return count() >= target || std::chrono::steady_clock::now() > deadline; });
  if (count() >= target) return;
  if (lazy) {
    lazy->grow(ptc);
  } else {
    std::static_pointer_cast<og::PRMstar>(planner)->growRoadmap(ptc);
  }
}

bool MlsPlanner::Impl::outgrew_space() const {
  const auto* plane = space->as<ob::CompoundStateSpace>()->getSubspace(0)->as<ob::SE2StateSpace>();
  const ob::RealVectorBounds& bounds = plane->getBounds();
  const auto tb = map.tile_bounds();
  const double s = map.tile_size() * map.resolution();
  return tb && (tb->min.x * s < bounds.low[0] || (tb->max.x + 1) * s > bounds.high[0] ||
                tb->min.y * s < bounds.low[1] || (tb->max.y + 1) * s > bounds.high[1]);
}

std::optional<double> MlsPlanner::Impl::fitting_yaw(const mapping::PatchRef& ref, double x,
                                                    double y, double preferred) const {
  for (int k = 0; k < kYawChoices; ++k) {
    const double yaw = std::remainder(preferred + 2.0 * M_PI * k / kYawChoices, 2.0 * M_PI);
    if (footprint_clear(surface, ref, x, y, yaw)) return yaw;
  }
  return std::nullopt;
}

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

std::uint64_t MlsPlanner::revision() const { return impl_->revision; }

const PatchGraph& MlsPlanner::graph() const { return *impl_->graph; }

std::optional<mapping::PatchRef> MlsPlanner::patch_at(const Eigen::Vector3d& p) const {
  return patch_near(impl_->surface, p.x(), p.y(), p.z());
}

TravelCosts MlsPlanner::travel_costs(const Eigen::Vector3d& from) const {
  check_position(impl_->map, from, "the position", "MlsPlanner::travel_costs");
  impl_->ensure_current();
  const auto ref = patch_at(from);
  if (!ref)
    throw std::invalid_argument("MlsPlanner::travel_costs: " + position_text(from) +
                                " is on no patch of the map");
  return planning::travel_costs(*impl_->graph, *ref);
}

bool MlsPlanner::can_stand(const Eigen::Vector3d& position, double preferred_yaw,
                           bool require_turning_room) const {
  Impl& m = *impl_;
  m.ensure_current();
  const auto ref = patch_at(position);
  if (!ref) return false;
  const auto node = m.graph->node(*ref);
  if (!node || !m.graph->traversable(*node)) return false;
  if (!m.fitting_yaw(*ref, position.x(), position.y(), preferred_yaw)) return false;
  return !require_turning_room || turning_room(m.surface, *ref, position.x(), position.y());
}

PlanResult MlsPlanner::plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                            std::optional<double> start_yaw) {
  Impl& m = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r;
  auto done = [&](PlanStatus status, std::string message) {
    r.status = status;
    r.message = std::move(message);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  check_position(m.map, start, "the start", "MlsPlanner::plan");
  check_position(m.map, goal, "the goal", "MlsPlanner::plan");
  check_yaw(start_yaw, "MlsPlanner::plan");
  m.ensure_current();
  const PatchGraph& graph = *m.graph;
  if (graph.traversable_nodes == 0)
    return done(PlanStatus::no_path, "the map has no traversable patch");
  const auto sref = patch_at(start);
  if (!sref)
    return done(PlanStatus::invalid_start,
                "the start " + position_text(start) + " is on no patch of the map");
  const auto gref = patch_at(goal);
  if (!gref)
    return done(PlanStatus::invalid_goal,
                "the goal " + position_text(goal) + " is on no patch of the map");
  const std::uint32_t sn = *graph.node(*sref), gn = *graph.node(*gref);
  if (!graph.traversable(sn)) {
    return done(
        PlanStatus::invalid_start,
        "the start " + position_text(start) +
            " is on a patch that is not traversable (an obstacle, a wall or too close to one)");
  }
  if (!graph.traversable(gn)) {
    return done(
        PlanStatus::invalid_goal,
        "the goal " + position_text(goal) +
            " is on a patch that is not traversable (an obstacle, a wall or too close to one)");
  }
  const double heading = std::atan2(goal.y() - start.y(), goal.x() - start.x());
  std::optional<double> syaw = start_yaw;
  if (syaw ? !footprint_clear(m.surface, *sref, start.x(), start.y(), *syaw)
           : !(syaw = m.fitting_yaw(*sref, start.x(), start.y(), heading))) {
    return done(PlanStatus::invalid_start,
                "the robot's footprint does not fit at the start " + position_text(start));
  }
  const auto gyaw = m.fitting_yaw(*gref, goal.x(), goal.y(), heading);
  if (!gyaw)
    return done(PlanStatus::invalid_goal,
                "the robot's footprint does not fit at the goal " + position_text(goal));
  if (graph.component(sn) != graph.component(gn)) {
    return done(PlanStatus::no_path,
                "the goal is not reachable from the start over traversable patches");
  }

  const SurfaceState s_state{start.x(), start.y(), *syaw, graph.centre[sn].z()};
  const SurfaceState g_state{goal.x(), goal.y(), *gyaw, graph.centre[gn].z()};
  ob::ScopedState<> s(m.space), g(m.space);
  write_state(s.get(), s_state);
  write_state(g.get(), g_state);
  const ScopedValue<detail::QueryEnds> ends(m.ends,
                                            {true, s_state, g_state, start_yaw.has_value()});
  auto pdef = m.problem();
  pdef->setStartAndGoalStates(s, g, 1e-6);
  // The roadmap planners end with their first solution (the cheapest roadmap path that
  // validates); RRT* refines for the whole time. No threshold comes from a known optimum.
  m.objective->setCostThreshold(ob::Cost(
      m.params.type == PlannerType::rrtstar ? 0.0 : std::numeric_limits<double>::infinity()));
  m.ensure_ready(pdef);
  m.invalidate_roadmap();
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(m.params.time_limit);
  std::size_t checks = 0;
  const ob::PlannerTerminationCondition ptc([&] {
    return (m.params.max_checks > 0 && ++checks > m.params.max_checks) ||
           std::chrono::steady_clock::now() > deadline;
  });
  const ob::PlannerStatus status = m.planner->solve(ptc);
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && !pdef->hasApproximateSolution();
  PlanStatus result = PlanStatus::timeout;
  std::string message =
      m.params.max_checks > 0 && checks > m.params.max_checks
          ? "no path found within " + std::to_string(m.params.max_checks) + " checks"
          : "no path found within " + std::to_string(m.params.time_limit) + " s";
  if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL) {
    result = status == ob::PlannerStatus::INVALID_START ? PlanStatus::invalid_start
                                                        : PlanStatus::invalid_goal;
    message = std::string("OMPL rejected the ") +
              (result == PlanStatus::invalid_start ? "start" : "goal") + " state";
  } else if (status != ob::PlannerStatus::TIMEOUT && status != ob::PlannerStatus::EXACT_SOLUTION &&
             status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    message = "OMPL ended with " + status.asString();
  }
  if (status == ob::PlannerStatus::EXACT_SOLUTION ||
      status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    og::PathGeometric p(*std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath()));
    if (exact && m.params.simplify) {
      // The checks read the surface's footprint: simplified with the margin, valid without it.
      const ScopedValue<double> margin(m.surface.footprint.clearance,
                                       m.surface.footprint.clearance + m.params.simplify_margin);
      m.shorten(p);
      if (m.params.simplify_margin > 0.0) m.keep_off(p);
      m.refine(p);
      m.shorten(p);
    }
    if (exact && !m.path_valid(p)) {
      message = "the planner returned a path that does not validate";
    } else {
      m.describe(p, r);
      result = exact ? PlanStatus::exact : PlanStatus::approximate;
      message = exact ? "" : "the path ends short of the goal";
    }
  }
  m.ends.active = false;
  if (m.lazy) {
    m.lazy->forget_query();  // keep the roadmap for the next query
  } else if (m.params.type == PlannerType::prmstar &&
             turning_room(m.surface, *sref, start.x(), start.y()) &&
             turning_room(m.surface, *gref, goal.x(), goal.y())) {
    m.planner->clearQuery();
  } else {
    m.make_planner();  // RRT*, or PRM* whose roadmap now holds ends without room to turn
  }
  return done(result, message);
}

void MlsPlanner::build_roadmap(double seconds) {
  Impl& m = *impl_;
  if (m.params.type == PlannerType::rrtstar) return;
  m.ensure_current();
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
  if (m.params.type == PlannerType::prmstar)
    return std::static_pointer_cast<og::PRMstar>(m.planner)->milestoneCount();
  return 0;
}

}  // namespace strata::planning
