#pragma once
/// @file Planning on the MLS surface with OMPL (DESIGN.md section 4): a derived layer of the map
/// (patch graph and roadmap, kept current from map deltas), paper eq. (1) as the objective,
/// paths a robot that turns in place and drives straight can follow, and a status on every result.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <strata/mapping/map_layer.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/patch_graph.hpp>
#include <strata/planning/step_cost.hpp>
#include <strata/planning/surface_walk.hpp>
#include <strata/planning/travel_costs.hpp>
#include <string>
#include <vector>

namespace strata::planning {

enum class PlannerType { prmstar, lazyprmstar, rrtstar };
std::optional<PlannerType> parse_planner_type(const std::string& name);
const char* to_string(PlannerType type);

enum class PlanStatus { exact, approximate, no_path, timeout, invalid_start, invalid_goal };
const char* to_string(PlanStatus status);

struct PlannerParams {
  PlannerType type = PlannerType::lazyprmstar;
  /// Per query [s]. LazyPRM* and PRM* stop at their first solution on the kept roadmap (its
  /// cheapest path that validates), or here; RRT* refines its tree for the whole time. At most
  /// an hour.
  double time_limit = 1.0;
  /// Also ends a query after this many of OMPL's termination checks (0: by time alone): a
  /// budget that does not depend on the machine's speed or load, so that a seeded run repeats
  /// anywhere. A LazyPRM* query that finds its path on the kept roadmap needs one; on indoor.sdf
  /// 10,000 take about 0.15-0.45 s.
  std::size_t max_checks = 0;
  /// The roadmap (PRM*, LazyPRM*) is grown to this many vertices per m^2 of traversable ground
  /// when the planner is made and after map updates; denser gives cheaper paths, slower queries.
  double roadmap_density = 2.5;
  std::size_t roadmap_min_vertices = 300;  ///< On small maps, at least this many.
  /// LazyPRM*: each new roadmap vertex connects to this many nearest vertices (LazyPRM's fixed-k
  /// rule); 0 uses PRM*'s e (1 + 1/d) log n, about 30 on a 60 x 60 m map, for paths no cheaper in
  /// the bench and queries about twice as slow (each searches three times as many edges).
  unsigned roadmap_neighbours = 10;
  bool simplify = true;  ///< Drop waypoints where the straight motion is valid and no dearer.
  /// Simplification (shortcuts, moved waypoints) keeps this much more clearance than the plan
  /// needs [m]: without it the straight segments it makes shave every door jamb and corner at
  /// exactly the clearance; where the margin does not fit, the planner's own waypoints stay.
  double simplify_margin = 0.0;
  std::uint32_t seed = 1;  ///< For the planner's sampling, so runs repeat.
  CostParams cost;
  Footprint footprint;
  /// The parameters the traversability layer is computed with: how far a map change moves
  /// traversability (mapping::change_reach) sets what an update recomputes.
  mapping::TraversabilityParams traversability;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const PlannerParams& params);

struct PlanResult {
  PlanStatus status = PlanStatus::no_path;
  /// x, y and the patch top z [m, map frame]; empty unless exact or approximate. The robot
  /// follows it by turning in place at each waypoint and driving straight to the next: every
  /// segment is checked with the footprint at every cell and the step rule, and every waypoint
  /// between the ends has room to turn.
  std::vector<Eigen::Vector3d> waypoints;
  double cost = std::numeric_limits<double>::infinity();  ///< Paper eq. (1) along the path.
  double length = 0.0;                                    ///< 3D length [m].
  double seconds = 0.0;
  std::string message;  ///< Why, for every status but exact.
};

/// Result of re-validating a path against the current map.
struct PathCheck {
  bool valid = true;
  int first_invalid_segment = -1;
  std::string reason;
};

/// What revalidate did.
struct Revalidation {
  PathCheck check;  ///< Of the path handed in.
  bool replanned = false;
  PlanResult plan;  ///< The path to follow: the one handed in when valid, else a new plan.
};

/// Plans on one map: a layer derived from it (DESIGN.md 2). Holds references to `map` and
/// `layer`; the map's owner calls update(map, delta) after every change of the map, once the
/// traversability layer has followed it. A planner that missed changes (its revision is not the
/// map's) recomputes in full before its next query; no patch index is kept across an update,
/// so merges of patches leave nothing dangling. The roadmap (PRM*, LazyPRM*) persists between
/// queries; LazyPRM* also keeps it across map changes, rechecking only what lies near the change;
/// PRM* rebuilds it then; RRT* plans afresh each query. Not thread-safe.
class MlsPlanner final : public mapping::MapLayer {
 public:
  /// Builds the patch graph and grows the roadmap.
  /// @throws std::invalid_argument on invalid params or a layer that does not cover the map.
  MlsPlanner(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
             const PlannerParams& params = {});
  ~MlsPlanner() override;
  MlsPlanner(const MlsPlanner&) = delete;
  MlsPlanner& operator=(const MlsPlanner&) = delete;

  /// Follows the change `delta` of the map (see mapping::MapLayer): updates the patch graph in
  /// the region it touched and notes the region for the roadmap, which is invalidated there
  /// before the next query (once for all the updates since), or recomputes both when the delta
  /// does not follow revision(). Grows the roadmap where the traversable ground grew.
  /// @throws std::invalid_argument when `map` is not the planner's map; std::logic_error when the
  /// traversability layer does not reflect map.revision().
  void update(const mapping::MlsMap& map, const mapping::MapDelta& delta) override;
  std::uint64_t revision() const override;

  /// Plans from `start` to `goal` (x, y, and z selecting the level: the patch whose top is
  /// closest, within the map's neighbour limit). `start_yaw`: the robot's heading [rad], when
  /// known; where the robot has no room to turn the first turn is checked from it. Runs no exact
  /// search: "no path" comes from the components of the patch graph.
  /// start == goal on traversable ground gives an exact path of two equal waypoints, cost 0.
  /// @throws std::invalid_argument when start or goal is not finite or lies beyond the map's
  /// range (mapping/map_range.hpp), or start_yaw is not finite.
  PlanResult plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                  std::optional<double> start_yaw = std::nullopt);

  /// Re-validates `waypoints` (from the robot's position to the goal) against the current map and
  /// replans from its first to its last point when it became invalid.
  /// @throws std::invalid_argument as check_path.
  Revalidation revalidate(const std::vector<Eigen::Vector3d>& waypoints,
                          std::optional<double> start_yaw = std::nullopt);

  /// Re-validates a path as the robot drives it: each segment straight with its heading and the
  /// footprint at every cell, room to turn at the waypoints between the ends (at the start, the
  /// turn from `start_yaw` when given). A path of one waypoint is valid where the robot can
  /// stand on traversable ground.
  /// @throws std::invalid_argument on an empty path, a waypoint that is not finite or beyond the
  /// map's range, or a start_yaw that is not finite.
  PathCheck check_path(const std::vector<Eigen::Vector3d>& waypoints,
                       std::optional<double> start_yaw = std::nullopt) const;

  /// Travel costs from the patch at `from` to every patch (one Dijkstra; DESIGN.md 4).
  /// @throws std::invalid_argument when `from` is on no patch of the map, not finite or beyond
  /// the map's range.
  TravelCosts travel_costs(const Eigen::Vector3d& from) const;
  /// The robot can stand at `position` (x, y, z selecting the level): its patch is traversable
  /// and the footprint fits at one of the headings plan() tries at a goal, which start from
  /// `preferred_yaw` (plan(): the heading from the start to the goal); with
  /// `require_turning_room` also with room to turn in place there (the disc of the footprint's
  /// half diagonal clear), so that it can leave in any direction.
  bool can_stand(const Eigen::Vector3d& position, double preferred_yaw = 0.0,
                 bool require_turning_room = false) const;
  /// The patch a position stands on (closest top within the map's neighbour limit); none for a
  /// position that is not finite or beyond the map's range.
  std::optional<mapping::PatchRef> patch_at(const Eigen::Vector3d& position) const;
  /// The patch graph of the current map revision.
  const PatchGraph& graph() const;

  /// Grows the roadmap for `seconds` more (no-op for RRT*).
  void build_roadmap(double seconds);
  std::size_t roadmap_vertices() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata::planning
