#pragma once
// Internal: loop-closure search and verification of the mapping pipeline (DESIGN.md 7).

#include <Eigen/Geometry>
#include <cstddef>
#include <functional>
#include <strata/estimation/pipeline_params.hpp>
#include <strata/estimation/pose_graph.hpp>
#include <vector>

#include "scan_store.hpp"

namespace strata::estimation::detail {

/// When each earlier scan was last tried as a loop-closure target (by the index of the scan that
/// tried it), so that a robot lingering near old ground does not try the same pair every scan.
struct LoopTries {
  std::vector<std::size_t> last_tried;  ///< SIZE_MAX: never.
};

struct LoopContext {
  const ScanStore& store;
  const PoseGraph& graph;  ///< Node k is scan k at its current estimate.
  std::function<Eigen::Isometry3d(std::size_t)> T_base_sensor;
};

/// Finds scans near scan `i` in space (within search_radius by the estimates) and at least
/// min_separation earlier, registers scan i to the nearest max_candidates of them scan to scan
/// from the estimated relative pose, and returns a loop-closure edge (from the old scan to i)
/// for each registration that converges with the required inlier ratio and fitness and moves the
/// estimate by no more than the limits. `candidates` counts the registrations tried.
std::vector<PoseGraphEdge> close_loops(const LoopContext& ctx, std::size_t i,
                                       const LoopClosureParams& loops,
                                       const RegistrationParams& registration,
                                       const PreprocessParams& preprocess, double sigma_translation,
                                       double sigma_rotation, LoopTries& tries,
                                       std::size_t& candidates);

}  // namespace strata::estimation::detail
