#pragma once
// Internal: the state of an MlsPlanner, shared by its query, update and path-check files.

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include <optional>
#include <strata/planning/mls_planner.hpp>
#include <string>

#include "ompl_surface.hpp"
#include "reusable_lazy_prm.hpp"

namespace strata::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct MlsPlanner::Impl {
  const mapping::MlsMap& map;
  const mapping::TraversabilityMap& layer;
  PlannerParams params;
  Surface surface;
  detail::QueryEnds ends;
  std::unique_ptr<PatchGraph> graph;  // stable address: the sampler reads it
  std::uint64_t revision = 0;
  ob::StateSpacePtr space;
  ob::SpaceInformationPtr si;
  std::shared_ptr<detail::StepCostObjective> objective;
  ob::PlannerPtr planner;
  std::shared_ptr<detail::ReusableLazyPrmStar> lazy;  // planner, when it is LazyPRM*
  bool planner_ready = false;

  Impl(const mapping::MlsMap& m, const mapping::TraversabilityMap& l, const PlannerParams& p);

  /// The layer must follow the map; a planner that missed changes recomputes in full.
  void ensure_current();
  /// Graph from scratch, a new state space and an empty roadmap grown to its density.
  void recompute();
  void build_space();
  void make_planner();
  void ensure_ready(const ob::ProblemDefinitionPtr& pdef);
  ob::ProblemDefinitionPtr problem() const;
  /// Grows the roadmap to roadmap_density over the traversable ground (PRM*, LazyPRM*).
  void grow_to_density();
  /// After a graph update: notes the cells whose change the roadmap must hear of (those above
  /// its thresholds), told at the next query (planner_update.cpp). A query follows a few
  /// updates; telling the roadmap after each walked all its edges each time.
  void note_roadmap_changes(const std::vector<CellChange>& changes);
  /// Before a query: vertices and edges whose verdict a noted change can alter (the footprint
  /// within its reach of a changed cell) become unchecked; edges whose walk crosses a changed
  /// cell get new weights, on the map as it is now.
  void invalidate_roadmap();
  std::vector<mapping::CellIndex> roadmap_changes;  // noted, not yet told
  /// True when the map's tiles have outgrown the state space's bounds.
  bool outgrew_space() const;

  /// A yaw at which the footprint fits at a position, trying `preferred` first.
  std::optional<double> fitting_yaw(const mapping::PatchRef& ref, double x, double y,
                                    double preferred) const;

  // Paths (planner_paths.cpp).
  bool path_valid(const og::PathGeometric& path) const;
  double motion_cost(const ob::State* a, const ob::State* b) const;
  /// Drops waypoints where the straight motion over them is valid and no dearer.
  void shorten(og::PathGeometric& path) const;
  /// Moves waypoints between the ends where their segments get cheaper and stay valid.
  void refine(og::PathGeometric& path) const;
  /// Moves each waypoint whose state or segments fail the checks (up to 0.3 m, to the cheapest
  /// place where they pass), so that with the simplification margin set the roadmap's own
  /// waypoints keep it too where there is room.
  void keep_off(og::PathGeometric& path) const;
  /// Waypoint i of `states` moved `step` [m] along direction d of kMoveDirections, onto the
  /// patch nearest its level: the cost of its two segments when that is below `bound` and the
  /// moved waypoint and both segments pass the checks (`trial` then holds it), else nullopt.
  static constexpr int kMoveDirections = 8;
  std::optional<double> moved_waypoint(const std::vector<ob::State*>& states, std::size_t i,
                                       double step, int d, double bound, ob::State* trial) const;
  /// Waypoints snapped to the patch tops the walk stands on, with the path's cost and length.
  void describe(const og::PathGeometric& path, PlanResult& r) const;
};

}  // namespace strata::planning
