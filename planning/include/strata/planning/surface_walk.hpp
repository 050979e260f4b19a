#pragma once
/// @file Moving over the MLS surface: which patch a position stands on, whether the robot's
/// footprint fits there, and the walk along a straight segment that both the OMPL motion
/// validator and the step-cost objective use.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/step_cost.hpp>
#include <string>

namespace strata::planning {

/// The robot's rectangle on the ground, centred on its reference point (Pioneer 2-AT defaults).
struct Footprint {
  double length = 0.50;                    ///< Along the heading [m].
  double width = 0.49;                     ///< Across it [m].
  double robot_height = 0.60;              ///< Free space needed above each patch under it [m].
  double max_slope = 25.0 * M_PI / 180.0;  ///< Height differences under the footprint may
                                           ///< follow this slope (plus max_step) [rad].
  /// Kept free around the rectangle on every side [m], in the footprint and the turning tests.
  double clearance = 0.0;
};

/// Radius of the disc that every rotation of the footprint covers, clearance included [m]: the
/// reach of the turning test and of a map change on the planner's verdicts.
inline double turning_radius(const Footprint& f) {
  return 0.5 * std::hypot(f.length, f.width) + f.clearance;
}

/// What a planner needs to know about the surface. The map and layer must outlive it.
struct Surface {
  const mapping::MlsMap* map = nullptr;
  const mapping::TraversabilityMap* traversability = nullptr;
  CostParams cost;
  Footprint footprint;
  double level_tolerance =
      0.5;  ///< A position at height z stands on a patch whose top is within this [m].
};

/// The patch of the cell at (x, y) whose top is closest to z, within level_tolerance.
std::optional<mapping::PatchRef> patch_near(const Surface& s, double x, double y, double z);

/// Traversability of a patch (0 when unknown to the layer).
float traversability(const Surface& s, const mapping::PatchRef& ref);

/// True when every cell whose square the footprint at (x, y, yaw) overlaps holds a patch on
/// the level of `centre` that is no wall (a vertical patch passes only where its top is level
/// with its neighbours, i.e. its base traversability is above 0: a landing on an abutment),
/// leaves robot_height of free space and whose height differs from the centre's by at most
/// max_step + distance * tan(max_slope).
bool footprint_clear(const Surface& s, const mapping::PatchRef& centre, double x, double y,
                     double yaw);

/// True when the footprint fits at every yaw at (x, y): the same test over the cells the disc of
/// the footprint's half diagonal overlaps, which every rotation of the rectangle covers. Where it
/// holds the robot can turn in place.
bool turning_room(const Surface& s, const mapping::PatchRef& centre, double x, double y);

/// True when the footprint fits at (x, y) at every yaw swept by turning in place from `yaw_from`
/// to `yaw_to` the short way (tested every 5 degrees and at both ends).
bool turn_clear(const Surface& s, const mapping::PatchRef& centre, double x, double y,
                double yaw_from, double yaw_to);

struct WalkResult {
  bool valid = false;
  double cost = 0.0;      ///< Sum of paper eq. (1) over the steps, with dist the 3D length walked.
  double length = 0.0;    ///< 3D length over the patch tops [m].
  mapping::PatchRef end;  ///< Patch reached.
  int steps = 0;          ///< Cells entered.
  std::string reason;     ///< Why the walk is invalid.
};

/// Walks the straight segment from `from` (standing on `start`) to `to`, entering one cell per step
/// (n = Chebyshev distance of the end cells, so a straight or diagonal run takes as many steps as
/// Dijkstra's 8-connected path and pays the same eq. (1) penalty). Each step goes to the patch of
/// the next cell closest to the current top; it must be traversable (t > 0) and within max_step.
/// With `check_footprint`, the footprint is tested at every step, yaw interpolated.
WalkResult walk_segment(const Surface& s, const mapping::PatchRef& start,
                        const Eigen::Vector2d& from, const Eigen::Vector2d& to, double yaw_from,
                        double yaw_to, bool check_footprint);

}  // namespace strata::planning
