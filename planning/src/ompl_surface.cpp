#include "ompl_surface.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>

namespace strata::planning::detail {
namespace {

const ob::SE2StateSpace::StateType* se2(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
}
double z_of(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
}

}  // namespace

SurfaceState read_state(const ob::State* s) {
  const auto* p = se2(s);
  return {p->getX(), p->getY(), p->getYaw(), z_of(s)};
}

void write_state(ob::State* s, const SurfaceState& v) {
  auto* cs = s->as<ob::CompoundState>();
  auto* p = cs->as<ob::SE2StateSpace::StateType>(0);
  p->setXY(v.x, v.y);
  p->setYaw(v.yaw);
  cs->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = v.z;
}

ob::StateSpacePtr make_surface_space(const mapping::MlsMap& map, double margin) {
  auto plane = std::make_shared<ob::SE2StateSpace>();
  plane->setSubspaceWeight(1, 0.0);  // turning on the spot is free: distance is the xy distance
  const auto bounds = map.tile_bounds();
  const auto heights = map.height_bounds();
  ob::RealVectorBounds xy(2);
  const double s = map.tile_size() * map.resolution();
  xy.setLow(0, (bounds ? bounds->min.x * s : 0.0) - margin);
  xy.setHigh(0, (bounds ? (bounds->max.x + 1) * s : 1.0) + margin);
  xy.setLow(1, (bounds ? bounds->min.y * s : 0.0) - margin);
  xy.setHigh(1, (bounds ? (bounds->max.y + 1) * s : 1.0) + margin);
  plane->setBounds(xy);
  auto level = std::make_shared<ob::RealVectorStateSpace>(1);
  level->setBounds((heights ? heights->first : 0.0) - margin,
                   (heights ? heights->second : 0.0) + margin);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(plane, 1.0);
  space->addSubspace(level, 1.0);
  space->lock();
  return space;
}

TraversableSampler::TraversableSampler(const ob::StateSpace* space, const PatchGraph* graph,
                                       const Surface* surface, std::uint32_t seed)
    : ob::StateSampler(space), graph_(graph), surface_(surface) {
  rng_.setLocalSeed(seed);
}

void TraversableSampler::sampleUniform(ob::State* state) {
  const PatchGraph& g = *graph_;
  bool written = false;
  if (g.traversable_nodes > 0) {
    const int last = static_cast<int>(g.nodes()) - 1;
    for (int tries = 0; tries < 1000; ++tries) {
      const auto id = static_cast<std::uint32_t>(rng_.uniformInt(0, last));
      if (!g.traversable(id)) continue;
      const Eigen::Vector3f& c = g.centre[id];
      const double h = 0.5 * g.resolution * 0.999;
      const SurfaceState s{c.x() + rng_.uniformReal(-h, h), c.y() + rng_.uniformReal(-h, h),
                           rng_.uniformReal(-M_PI, M_PI), c.z()};
      write_state(state, s);
      written = true;
      const auto ref = patch_near(*surface_, s.x, s.y, s.z);
      if (ref && turning_room(*surface_, *ref, s.x, s.y)) return;
    }
  }
  if (!written) space_->allocDefaultStateSampler()->sampleUniform(state);
}

void TraversableSampler::sampleUniformNear(ob::State* state, const ob::State* near,
                                           double distance) {
  const SurfaceState n = read_state(near);
  write_state(state,
              {n.x + rng_.uniformReal(-distance, distance),
               n.y + rng_.uniformReal(-distance, distance), rng_.uniformReal(-M_PI, M_PI), n.z});
}

void TraversableSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  const SurfaceState m = read_state(mean);
  write_state(state, {m.x + rng_.gaussian(0.0, std_dev), m.y + rng_.gaussian(0.0, std_dev),
                      rng_.uniformReal(-M_PI, M_PI), m.z});
}

bool SurfaceValidityChecker::isValid(const ob::State* state) const {
  const SurfaceState s = read_state(state);
  const auto ref = patch_near(surface_, s.x, s.y, s.z);
  if (!ref || traversability(surface_, *ref) <= 0.0f) return false;
  if (turning_room(surface_, *ref, s.x, s.y)) return true;
  return (ends_.is_start(s) || ends_.is_goal(s)) &&
         footprint_clear(surface_, *ref, s.x, s.y, s.yaw);
}

bool robot_motion_valid(const Surface& s, const SurfaceState& a, const SurfaceState& b,
                        bool at_start, std::optional<double> start_yaw) {
  const auto from = patch_near(s, a.x, a.y, a.z);
  const auto to = patch_near(s, b.x, b.y, b.z);
  if (!from || !to) return false;
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::hypot(dx, dy) < 1e-9) return *from == *to;
  const double heading = std::atan2(dy, dx);
  // Between the ends a state has room to turn; at the start the turn to the heading is checked
  // from the robot's heading, or, not knowing it, the footprint along the heading.
  if (at_start && !turning_room(s, *from, a.x, a.y) &&
      !(start_yaw ? turn_clear(s, *from, a.x, a.y, *start_yaw, heading)
                  : footprint_clear(s, *from, a.x, a.y, heading))) {
    return false;
  }
  const WalkResult w = walk_segment(s, *from, {a.x, a.y}, {b.x, b.y}, heading, heading, true);
  return w.valid && w.end == *to;
}

bool SurfaceMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const SurfaceState a = read_state(s1), b = read_state(s2);
  const bool start = ends_.is_start(a);
  return robot_motion_valid(surface_, a, b, start,
                            start && ends_.yaw_known ? std::optional<double>(a.yaw) : std::nullopt);
}

bool SurfaceMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                         std::pair<ob::State*, double>& last_valid) const {
  if (checkMotion(s1, s2)) return true;
  // Walk back in halves to a prefix that is valid (enough for the planners' extend steps).
  double f = 0.5;
  ob::State* probe = si_->allocState();
  for (int i = 0; i < 8; ++i, f *= 0.5) {
    si_->getStateSpace()->interpolate(s1, s2, f, probe);
    if (checkMotion(s1, probe)) break;
  }
  if (last_valid.first) si_->copyState(last_valid.first, probe);
  last_valid.second = f < 0.005 ? 0.0 : f;
  si_->freeState(probe);
  return false;
}

StepCostObjective::StepCostObjective(const ob::SpaceInformationPtr& si, const Surface& surface)
    : ob::OptimizationObjective(si), surface_(surface) {
  description_ = "MLS step cost (paper eq. 1)";
}

ob::Cost StepCostObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  if (s1 == cached_from_ && s2 == cached_to_) {
    cached_from_ = cached_to_ = nullptr;
    return ob::Cost(cached_cost_);
  }
  const SurfaceState a = read_state(s1), b = read_state(s2);
  const double straight = std::hypot(b.x - a.x, b.y - a.y);
  const auto from = patch_near(surface_, a.x, a.y, a.z);
  if (!from) return ob::Cost(kBrokenMotion + straight);
  const WalkResult w = walk_segment(surface_, *from, {a.x, a.y}, {b.x, b.y}, a.yaw, b.yaw, false);
  const auto to = patch_near(surface_, b.x, b.y, b.z);
  return ob::Cost(w.valid && to && w.end == *to ? w.cost : kBrokenMotion + straight);
}

bool StepCostObjective::walkable(const ob::State* s1, const ob::State* s2) const {
  cached_from_ = cached_to_ = nullptr;
  const double c = motionCost(s1, s2).value();
  cached_from_ = s1;
  cached_to_ = s2;
  cached_cost_ = c;
  return c < kBrokenMotion;
}

ob::Cost StepCostObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  const SurfaceState a = read_state(s1), b = read_state(s2);
  return ob::Cost(std::hypot(b.x - a.x, b.y - a.y));
}

}  // namespace strata::planning::detail
