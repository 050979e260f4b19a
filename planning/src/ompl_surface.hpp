#pragma once
// Internal: the OMPL side of planning on the MLS surface. A state is (x, y, yaw) plus the height z
// that selects the level (which patch of the cell); the level follows from continuity along a
// motion (DESIGN.md section 4).

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
#include <optional>
#include <strata/planning/dijkstra.hpp>
#include <strata/planning/surface_walk.hpp>
#include <vector>

namespace strata::planning::detail {

namespace ob = ompl::base;

struct SurfaceState {
  double x = 0, y = 0, yaw = 0, z = 0;
};

SurfaceState read_state(const ob::State* s);
void write_state(ob::State* s, const SurfaceState& v);

/// SE2 (yaw weighted 0: the robot turns on the spot) x R (z). Bounds: the map's, plus `margin` [m].
ob::StateSpacePtr make_surface_space(const mapping::MlsMap& map, double margin);

/// Samples uniformly over the traversable patches of the graph (rejection over its node ids),
/// keeping only positions with room to turn, where a roadmap vertex can be valid.
class TraversableSampler : public ob::StateSampler {
 public:
  TraversableSampler(const ob::StateSpace* space, const PatchGraph* graph, const Surface* surface,
                     std::uint32_t seed);
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override;

 private:
  const PatchGraph* graph_;
  const Surface* surface_;
};

/// The ends of the current query: they may lack room to turn (the robot stands there aligned,
/// or stops there), all other states need it.
struct QueryEnds {
  bool active = false;
  SurfaceState start, goal;
  bool yaw_known = false;  ///< The start's yaw is the robot's heading (else one that fits).
  bool is_start(const SurfaceState& s) const {
    return active && s.x == start.x && s.y == start.y && s.z == start.z;
  }
  bool is_goal(const SurfaceState& s) const {
    return active && s.x == goal.x && s.y == goal.y && s.z == goal.z;
  }
};

/// Valid: the state stands on a traversable patch with room to turn in place (a query's start or
/// goal: the footprint fits at its yaw).
class SurfaceValidityChecker : public ob::StateValidityChecker {
 public:
  SurfaceValidityChecker(const ob::SpaceInformationPtr& si, const Surface& surface,
                         const QueryEnds& ends)
      : ob::StateValidityChecker(si), surface_(surface), ends_(ends) {}
  bool isValid(const ob::State* state) const override;

 private:
  const Surface& surface_;
  const QueryEnds& ends_;
};

/// The robot's motion between two states: turn in place at the first to the heading of the
/// segment (checked where the state has no room to turn), drive straight with that heading
/// (walk_segment with the footprint at every cell) and reach the second state's own patch.
class SurfaceMotionValidator : public ob::MotionValidator {
 public:
  SurfaceMotionValidator(const ob::SpaceInformationPtr& si, const Surface& surface,
                         const QueryEnds& ends)
      : ob::MotionValidator(si), surface_(surface), ends_(ends) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override;

 private:
  const Surface& surface_;
  const QueryEnds& ends_;
};

/// The motion from a to b as the robot drives it. `at_start`: a is where the robot stands, maybe
/// without room to turn: the turn from `start_yaw` to the heading is checked (not knowing it, the
/// footprint along the heading).
bool robot_motion_valid(const Surface& s, const SurfaceState& a, const SurfaceState& b,
                        bool at_start, std::optional<double> start_yaw);

/// Integrates paper eq. (1) along a motion (walk_segment's cost). A motion that cannot be walked
/// costs kBrokenMotion more than its length, so that lazy planners try it last.
class StepCostObjective : public ob::OptimizationObjective {
 public:
  static constexpr double kBrokenMotion = 1e6;
  StepCostObjective(const ob::SpaceInformationPtr& si, const Surface& surface);
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override;
  /// The straight xy distance: never above the true cost.
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override;
  /// True when the walk from s1 to s2 exists (no level jump, no step over the limit, only
  /// traversable patches): the roadmap's connection filter. Its cost is kept for the
  /// motionCost call on the same pair that follows.
  bool walkable(const ob::State* s1, const ob::State* s2) const;

 private:
  const Surface& surface_;
  mutable const ob::State* cached_from_ = nullptr;
  mutable const ob::State* cached_to_ = nullptr;
  mutable double cached_cost_ = 0.0;
};

}  // namespace strata::planning::detail
