#pragma once
/// @file One exploration decision: frontiers, candidates, travel costs, information gain and
/// utility, ending in the next viewpoint (DESIGN.md section 5) — what the loop calls after each
/// scan that leaves the robot without a valid goal.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <optional>
#include <strata/exploration/candidates.hpp>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/exploration/exploration_params.hpp>
#include <strata/exploration/frontier_clusters.hpp>
#include <strata/exploration/information_gain.hpp>
#include <strata/exploration/utility.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/raycast_grid.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/patch_graph.hpp>
#include <strata/robot/robot_model.hpp>
#include <vector>

namespace strata::exploration {

struct Decision {
  /// Where the travel costs start: the robot's patch, or the nearest traversable one; nullopt
  /// when the robot stands on no traversable ground (there are no candidates then).
  std::optional<mapping::PatchRef> start;
  FrontierClusters frontiers;
  CandidateSet candidates;
  /// paper and max-gain: the sampled candidates with gain, cost and utility; nearest-frontier:
  /// the cheapest candidate that passes the checks (Yamauchi: the cheapest of all), with its
  /// cost and gain.
  std::vector<Evaluation> evaluated;
  std::optional<std::size_t> chosen;  ///< Index into `evaluated`; nullopt: nothing left to explore.
  /// The chosen candidate's pose T_world_base, heading from the robot towards it.
  Eigen::Isometry3d T_world_goal = Eigen::Isometry3d::Identity();
  /// Patches of the cheapest path from `start` to the chosen candidate (the Dijkstra's).
  std::vector<mapping::PatchRef> path;
  struct Seconds {
    double frontiers = 0.0;   ///< Clustering.
    double travel = 0.0;      ///< Patch graph and Dijkstra.
    double candidates = 0.0;  ///< Virtual beams, line of sight, unseen area.
    /// Drawing the sample: each draw's line of sight and unseen area, and the footprint test.
    double confirm = 0.0;
    double gain = 0.0;  ///< Information gain of the evaluated candidates.
    double total = 0.0;
  } seconds;

  /// The chosen candidate, or nullptr.
  const Candidate* best() const {
    return chosen ? &candidates.candidates[evaluated[*chosen].candidate] : nullptr;
  }
};

/// Chooses the next viewpoint for one robot. Holds the robot's scan rays and the gain buffers
/// (state persists between decisions); not thread-safe.
class ViewpointSelector {
 public:
  /// @throws std::invalid_argument when validate(params) reports a problem or the robot cannot
  /// scan params.scan_pattern.
  explicit ViewpointSelector(const robot::RobotModel& model, const ExplorationParams& params = {});

  /// The next viewpoint for the robot at T_world_base on `map`, whose explored / frontier state
  /// is `layer` and traversability `traversability` (both reflecting `map`). `decision` (a
  /// counter of the loop) varies the sampling seed from one decision to the next. `graph`: the
  /// patch graph of this map revision when the caller keeps one (the planner's).
  /// @throws std::invalid_argument when the pose is not finite.
  Decision decide(const mapping::MlsMap& map, const ExplorationLayer& layer,
                  const mapping::TraversabilityMap& traversability,
                  const Eigen::Isometry3d& T_world_base, std::uint64_t decision = 0,
                  const planning::PatchGraph* graph = nullptr);

  /// I(v) of the robot standing on `patch` heading `yaw` [rad] (standing_pose), on `grid`'s
  /// map; nullopt when the map has no such patch.
  std::optional<GainResult> gain_at(const mapping::RaycastGrid& grid,
                                    const mapping::PatchRef& patch, double yaw);

  /// A disc around a point (map frame [m]) where no candidate may stand.
  struct Exclusion {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    double radius = 0.0;
  };
  /// Candidates whose ground point lies within one of `discs` (horizontally, and within 0.5 m
  /// in height) are left out of every later decision before sampling: the loop's places
  /// already scanned from and viewpoints that no path reached.
  /// @throws std::invalid_argument on a negative or non-finite radius.
  void exclude_near(std::vector<Exclusion> discs);
  /// Candidates for which `fn` says false are not evaluated: the sample is drawn in its seeded
  /// random order until `samples` admissible ones are found (nearest-frontier: the cheapest
  /// admissible one is the only evaluation); `fn` is asked only as far as that needs. The loop
  /// asks the planner whether the robot's footprint fits there. Empty: all pass.
  void set_admissible(std::function<bool(const Candidate&)> fn) { admissible_ = std::move(fn); }

  const ExplorationParams& params() const { return params_; }
  const robot::RobotModel& model() const { return model_; }
  /// Height of the sensor above the ground [m] (sensor_height(model)).
  double sensor_height() const { return sensor_height_; }

 private:
  static const ExplorationParams& checked(const ExplorationParams& params);
  void keep_inside_region(const mapping::MlsMap& map, FrontierClusters& clusters) const;
  void drop_excluded(CandidateSet& set) const;
  std::vector<std::size_t> draw_sample(const mapping::RaycastGrid& grid,
                                       const ExplorationLayer& layer, CandidateSet& set,
                                       bool nearest, std::uint64_t seed) const;

  robot::RobotModel model_;
  ExplorationParams params_;
  GainEvaluator gain_;
  double sensor_height_;
  std::vector<Exclusion> excluded_;
  std::function<bool(const Candidate&)> admissible_;
};

}  // namespace strata::exploration
