#pragma once
// Internal: registration of a scan against the latest scans (RegistrationTarget::scans, slam6d's
// metascan) and the joint refinement of all scans in MappingPipeline::finish().

#include <Eigen/Geometry>
#include <cstddef>
#include <deque>
#include <functional>
#include <strata/estimation/pipeline_params.hpp>
#include <utility>
#include <vector>

#include "scan_store.hpp"

namespace strata::estimation::detail {

using PoseOf = std::function<Eigen::Isometry3d(std::size_t)>;

/// A scan's points as metascan registration uses them: the range limits of `pre`, then voxels of
/// `voxel_size`.
std::vector<Eigen::Vector3f> metascan_cloud(const std::vector<Eigen::Vector3f>& raw_sensor,
                                            const PreprocessParams& pre, double voxel_size);

/// The downsampled points (sensor frame) of the latest `keep` scans.
class Metascan {
 public:
  explicit Metascan(int keep) : keep_(static_cast<std::size_t>(keep)) {}
  void add(std::size_t index, std::vector<Eigen::Vector3f> points_sensor);
  bool empty() const { return scans_.empty(); }
  /// Their points in the map frame, scan k placed at T_map_sensor(k).
  std::vector<Eigen::Vector3f> target(const PoseOf& T_map_sensor) const;

 private:
  std::size_t keep_;
  std::deque<std::pair<std::size_t, std::vector<Eigen::Vector3f>>> scans_;
};

struct RefinementStats {
  int rounds = 0;                 ///< Rounds run.
  std::size_t registrations = 0;  ///< Tried.
  std::size_t rejected = 0;       ///< Failed or outside the acceptance limits: pose kept.
  double last_move = 0.0;         ///< Largest translation of the last round [m].
};

/// Rounds of re-registering every scan but the first (the gauge) against the points of all other
/// scans within params.refinement_radius at their current estimates, each new pose used at once.
/// A result is taken when the registration is ok and passes the inlier-ratio, fitness and
/// (fixed, not per-metre) correction limits of `acceptance`. Stops early when no scan moves by
/// more than 1 mm.
RefinementStats refine_jointly(const ScanStore& store, std::vector<Eigen::Isometry3d>& T_map_base,
                               const PoseOf& T_base_sensor, const PreprocessParams& pre,
                               const MetascanParams& params, const RegistrationParams& registration,
                               const AcceptanceParams& acceptance);

}  // namespace strata::estimation::detail
