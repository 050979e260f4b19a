#pragma once
/// @file Travel costs T(v) from the robot to every patch: one Dijkstra over the patch graph per
/// decision (DESIGN.md section 4, paper eq. 1).

#include <Eigen/Core>
#include <optional>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/patch_graph.hpp>
#include <strata/planning/step_cost.hpp>
#include <strata/planning/travel_costs.hpp>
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

/// Cheapest costs from one start patch to every patch, and the paths: planning's one Dijkstra
/// (DESIGN.md 4) seen as exploration uses it.
class TravelCosts {
 public:
  explicit TravelCosts(planning::TravelCosts costs) : costs_(std::move(costs)) {}

  /// The patch the costs start from.
  mapping::PatchRef start() const { return costs_.source(); }
  /// Accumulated step cost of the cheapest path to `ref`; nullopt when unreachable or unknown.
  std::optional<double> cost(const mapping::PatchRef& ref) const;
  bool reachable(const mapping::PatchRef& ref) const { return cost(ref).has_value(); }
  /// Patches from the start to `ref`, both included; empty when `ref` is unreachable.
  std::vector<mapping::PatchRef> path(const mapping::PatchRef& ref) const {
    return costs_.path(ref);
  }
  /// Patches that can be reached (the start included).
  std::size_t reachable_count() const { return costs_.reachable_count(); }

 private:
  planning::TravelCosts costs_;
};

/// The travel costs from the robot standing at `ground` (its ground contact point, map frame
/// [m]): one Dijkstra from its patch (the patch of that cell whose top is closest to ground.z(),
/// within max_neighbour_dz) over the graph of traversable patches. nullopt when neither that
/// patch nor one within start_search_radius is traversable. `graph`: the patch graph of this
/// map revision when the caller keeps one (the planner does, updated from deltas); otherwise it
/// is built here.
/// @throws std::invalid_argument on invalid params.
std::optional<TravelCosts> compute_travel_costs(const mapping::MlsMap& map,
                                                const mapping::TraversabilityMap& traversability,
                                                const Eigen::Vector3d& ground,
                                                const TravelParams& params = {},
                                                const planning::PatchGraph* graph = nullptr);

}  // namespace strata::exploration
