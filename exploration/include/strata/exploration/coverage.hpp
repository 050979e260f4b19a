#pragma once
/// @file Run metrics against a ground truth (DESIGN.md section 5): coverage and map error of a
/// built map, judged on the ground-truth MLS map of the world (sim::ground_truth_map in
/// simulation, a surveyed map elsewhere).

#include <Eigen/Geometry>
#include <cstddef>
#include <functional>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/step_cost.hpp>
#include <vector>

namespace strata::exploration {

struct CoverageParams {
  /// A built patch in the same cell counts for a ground-truth patch within this in height [m].
  double height_tolerance = 0.1;
  /// Built patches farther than this from every ground-truth patch of their cell are left out
  /// of the map error (another surface: a table top over the floor the truth lacks) [m].
  double error_gate = 0.5;
  mapping::TraversabilityParams traversability;  ///< Reachability on the ground truth.
  planning::CostParams cost;
};

/// Map error of a built map.
struct MapError {
  double rmse = 0.0;          ///< Height RMS error of the matched built horizontal patches [m].
  std::size_t matched = 0;    ///< Built horizontal patches with a ground-truth patch in reach.
  std::size_t unmatched = 0;  ///< Built horizontal patches without.
};

/// The ground-truth patches that coverage counts: the horizontal patches reachable from the
/// robot's start (connected to its patch in the truth's traversable patch graph).
class CoverageReference {
 public:
  /// `truth`: the ground-truth map in the world frame; `start_world`: the robot's ground contact
  /// point at the start, world frame [m].
  /// @throws std::invalid_argument when the start stands on no patch of the truth, or on one
  /// the robot cannot drive on (not traversable in the truth).
  CoverageReference(mapping::MlsMap truth, const Eigen::Vector3d& start_world,
                    const CoverageParams& params = {});

  /// Reference patches (the denominator of coverage).
  std::size_t size() const { return points_.size(); }
  /// The reference patches' tops at their cell centres, world frame, in the order coverage()
  /// asks about them.
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  const mapping::MlsMap& truth() const { return truth_; }

  /// Share of the reference patches that `built` holds as explored (by `layer`): a patch in
  /// the same cell within height_tolerance. `T_map_world` maps world points into the built
  /// map's frame. In [0, 1]; 0 for an empty reference.
  double coverage(const mapping::MlsMap& built, const ExplorationLayer& layer,
                  const Eigen::Isometry3d& T_map_world) const;
  /// The same judged by `explored(p, tolerance)`: does the built map hold an explored patch in
  /// the cell of p (map frame) within `tolerance` of p.z()? For maps known only by what was
  /// published of them (a ROS node's map cloud).
  double coverage(const std::function<bool(const Eigen::Vector3d&, double)>& explored,
                  const Eigen::Isometry3d& T_map_world) const;

  /// Height error of the built map's horizontal patches against the truth.
  MapError map_error(const mapping::MlsMap& built, const Eigen::Isometry3d& T_map_world) const;

 private:
  mapping::MlsMap truth_;
  CoverageParams params_;
  std::vector<Eigen::Vector3d> points_;  // reference patch tops at their cell centres, world frame
};

}  // namespace strata::exploration
