#pragma once
// A path the robot can follow along a chain of patch positions (the Dijkstra's cheapest path),
// for when OMPL finds none in its time.

#include <Eigen/Core>
#include <optional>
#include <strata/planning/mls_planner.hpp>
#include <vector>

namespace strata::exploration {

/// Sum of the segment lengths through `points` [m].
double polyline_length(const std::vector<Eigen::Vector3d>& points);

/// Straight segments through `points` (map frame; the first is the robot's ground point): from
/// each waypoint the segment reaches as far along the chain as the planner's check_path allows
/// (footprint at every cell, step rule, room to turn at the waypoint). Status exact with the
/// waypoints, or no_path with the reason when even the next point cannot be reached.
planning::PlanResult straight_segments_along(const planning::MlsPlanner& planner,
                                             const std::vector<Eigen::Vector3d>& points,
                                             std::optional<double> start_yaw);

}  // namespace strata::exploration
