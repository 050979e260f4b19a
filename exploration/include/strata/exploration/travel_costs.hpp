#pragma once
/// @file Travel costs T(v) from the robot to every patch: one Dijkstra over the patch graph per
/// decision (DESIGN.md section 4, paper eq. 1).

#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/dijkstra.hpp>
#include <strata/planning/patch_graph.hpp>
#include <strata/planning/step_cost.hpp>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace strata::exploration {

struct TravelParams {
  planning::CostParams cost;  ///< Step costs of paper eq. (1).
  /// When the robot's own patch is not traversable (often unseen right after a scan: the laser
  /// does not reach the ground under the robot), the start is the nearest traversable patch
  /// within this distance at about the robot's level [m].
  double start_search_radius = 1.0;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const TravelParams& params);

/// Cheapest costs from one start patch to every patch, and the paths.
class TravelCosts {
 public:
  TravelCosts(planning::PatchGraph graph, planning::DijkstraResult result, int tile_log2);

  /// The patch the costs start from.
  mapping::PatchRef start() const;
  /// Accumulated step cost of the cheapest path to `ref`; nullopt when unreachable or unknown.
  std::optional<double> cost(const mapping::PatchRef& ref) const;
  bool reachable(const mapping::PatchRef& ref) const { return cost(ref).has_value(); }
  /// Patches from the start to `ref`, both included; empty when `ref` is unreachable.
  std::vector<mapping::PatchRef> path(const mapping::PatchRef& ref) const;
  /// Patches that can be reached (the start included).
  std::size_t reachable_count() const;

 private:
  planning::PatchGraph graph_;
  planning::DijkstraResult result_;
  int tile_log2_;
};

/// The travel costs from the robot standing at `ground` (its ground contact point, map frame
/// [m]): one Dijkstra from its patch (the patch of that cell whose top is closest to ground.z(),
/// within max_neighbour_dz) over the graph of traversable patches. nullopt when neither that
/// patch nor one within start_search_radius is traversable.
/// The only place exploration calls planning for costs: the planner's many-goal API replaces
/// this body when it lands.
/// @throws std::invalid_argument on invalid params.
std::optional<TravelCosts> compute_travel_costs(const mapping::MlsMap& map,
                                                const mapping::TraversabilityMap& traversability,
                                                const Eigen::Vector3d& ground,
                                                const TravelParams& params = {});

}  // namespace strata::exploration
