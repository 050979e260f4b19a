#pragma once
/// @file Planning on the MLS surface with OMPL (DESIGN.md section 4): a roadmap kept between
/// queries and map updates, paper eq. (1) as the objective, and a status on every result.

#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/step_cost.hpp>
#include <strata/planning/surface_walk.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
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
  double time_limit = 1.0;       ///< Per query [s].
  /// Compute the exact optimum of every query (A* over the patch graph): it decides "no path"
  /// exactly, reports dijkstra_cost and lets the query stop within cost_tolerance of it. Off,
  /// "no path" comes from the graph's connected components and the query returns its first
  /// solution, which saves the A* time (on a 60 x 60 m map, about half of a query).
  bool exact_reference = true;
  /// With exact_reference: stop as soon as the path costs at most (1 + cost_tolerance) times the
  /// optimum; a negative value uses the whole time limit.
  double cost_tolerance = 0.10;
  bool simplify = true;          ///< Shortcut the path (only changes that stay valid and cheaper).
  std::uint32_t seed = 1;        ///< For the planner's sampling, so runs repeat.
  CostParams cost;
  Footprint footprint;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const PlannerParams& params);

struct PlanResult {
  PlanStatus status = PlanStatus::no_path;
  std::vector<Eigen::Vector3d> waypoints;  ///< x, y and the patch top z [m]; empty unless exact/approximate.
  double cost = std::numeric_limits<double>::infinity();           ///< Paper eq. (1) along the path.
  double length = 0.0;                                              ///< 3D length [m].
  double dijkstra_cost = std::numeric_limits<double>::infinity();  ///< The exact optimum (with exact_reference).
  double seconds = 0.0;
  std::string message;  ///< Why, for every status but exact.
};

/// Result of re-validating a path against the current map.
struct PathCheck {
  bool valid = true;
  int first_invalid_segment = -1;
  std::string reason;
};

/// Plans on one map. Keeps references to `map` and `layer`: after changing them (a new scan and
/// update_traversability), call map_changed with the touched cells before the next query.
/// The roadmap (PRM*, LazyPRM*) persists between queries; LazyPRM* also keeps it across map
/// changes, rechecking only what lies near the change; PRM* rebuilds it then; RRT* plans afresh
/// each query.
class MlsPlanner {
 public:
  /// @throws std::invalid_argument on invalid params or a layer that does not cover the map.
  MlsPlanner(const mapping::MlsMap& map, const mapping::TraversabilityMap& layer,
             const PlannerParams& params = {});
  ~MlsPlanner();
  MlsPlanner(const MlsPlanner&) = delete;
  MlsPlanner& operator=(const MlsPlanner&) = delete;

  /// Plans from `start` to `goal` (x, y, and z selecting the level: the patch whose top is closest).
  /// @throws std::invalid_argument when start or goal has no patch within the level tolerance.
  PlanResult plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

  /// Grows the roadmap for `seconds` ahead of queries (no-op for RRT*).
  void build_roadmap(double seconds);
  std::size_t roadmap_vertices() const;

  /// The map and layer changed in (at most) these cells.
  void map_changed(const std::vector<mapping::CellIndex>& cells);

  /// Re-validates a path (as returned by plan) against the current map.
  PathCheck check_path(const std::vector<Eigen::Vector3d>& waypoints) const;

  /// Exact cost of the cheapest patch path (paper eq. 1) between two positions; infinity if none.
  double dijkstra_cost(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata::planning
