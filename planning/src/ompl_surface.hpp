#pragma once
// Internal: the OMPL side of planning on the MLS surface. A state is (x, y, yaw) plus the height z
// that selects the level (which patch of the cell); the level follows from continuity along a
// motion (DESIGN.md section 4).

#include <strata/planning/dijkstra.hpp>
#include <strata/planning/surface_walk.hpp>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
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

/// What the sampler draws from; replaced (not mutated) when the map changes, so samplers that
/// the planners allocated earlier see the current set through the pointer.
struct SamplingSet {
  std::shared_ptr<const PatchGraph> graph;
  std::vector<std::uint32_t> traversable;  ///< Nodes with t > 0.
};

/// Samples uniformly over the traversable patches.
class TraversableSampler : public ob::StateSampler {
 public:
  TraversableSampler(const ob::StateSpace* space, const std::shared_ptr<const SamplingSet>* set,
                     std::uint32_t seed);
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override;

 private:
  const std::shared_ptr<const SamplingSet>* set_;
};

/// Valid: the state stands on a traversable patch and the footprint fits.
class SurfaceValidityChecker : public ob::StateValidityChecker {
 public:
  SurfaceValidityChecker(const ob::SpaceInformationPtr& si, const Surface& surface)
      : ob::StateValidityChecker(si), surface_(surface) {}
  bool isValid(const ob::State* state) const override;

 private:
  const Surface& surface_;
};

/// A motion is valid when walk_segment (footprint included) reaches the end state's own patch:
/// no level jumps, no steps above the limit, no non-traversable patch on the way.
class SurfaceMotionValidator : public ob::MotionValidator {
 public:
  SurfaceMotionValidator(const ob::SpaceInformationPtr& si, const Surface& surface)
      : ob::MotionValidator(si), surface_(surface) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override;

 private:
  const Surface& surface_;
};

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

 private:
  const Surface& surface_;
};

}  // namespace strata::planning::detail
