#include <cmath>
#include <strata/estimation/registration_params.hpp>
#include <strata/estimation/registration_result.hpp>

namespace strata::estimation {
namespace {

bool positive(double v) { return v > 0.0 && std::isfinite(v); }

}  // namespace

std::string validate(const RegistrationParams& params) {
  const CoarseParams& c = params.coarse;
  const RefineParams& r = params.refine;
  if (c.method != CoarseMethod::none) {
    if (!positive(c.voxel_size)) return "coarse.voxel_size must be > 0";
    if (!positive(c.max_correspondence_distance)) {
      return "coarse.max_correspondence_distance must be > 0";
    }
    if (c.max_iterations < 1) return "coarse.max_iterations must be >= 1";
    if (!(c.transformation_epsilon >= 0.0)) return "coarse.transformation_epsilon must be >= 0";
    if (!positive(c.map_radius)) return "coarse.map_radius must be > 0";
  }
  if (!positive(r.max_correspondence_distance)) {
    return "refine.max_correspondence_distance must be > 0";
  }
  if (r.max_iterations < 1) return "refine.max_iterations must be >= 1";
  if (r.solver_iterations < 1) return "refine.solver_iterations must be >= 1";
  if (r.subsample_points < 0) return "refine.subsample_points must be >= 0";
  if (!positive(r.loss_scale)) return "refine.loss_scale must be > 0";
  if (!(r.translation_tolerance >= 0.0) || !(r.rotation_tolerance >= 0.0)) {
    return "refine tolerances must be >= 0";
  }
  if (r.plane_neighbours < 5) return "refine.plane_neighbours must be >= 5";
  if (!(r.max_plane_variation > 0.0 && r.max_plane_variation <= 1.0 / 3.0 + 1e-9)) {
    return "refine.max_plane_variation must be in (0, 1/3]";
  }
  if (r.wall_search_cells < 0 || r.wall_search_cells > 10) {
    return "refine.wall_search_cells must be in [0, 10]";
  }
  if (!positive(r.inlier_distance)) return "refine.inlier_distance must be > 0";
  if (!positive(r.max_wall_distance)) return "refine.max_wall_distance must be > 0";
  if (!(r.max_height_distance >= 0.0) || !std::isfinite(r.max_height_distance))
    return "refine.max_height_distance must be finite and >= 0";
  if (r.min_correspondences < 6) return "refine.min_correspondences must be >= 6";
  if (!(r.min_inlier_ratio >= 0.0 && r.min_inlier_ratio <= 1.0)) {
    return "refine.min_inlier_ratio must be in [0, 1]";
  }
  if (!(r.degeneracy_threshold >= 0.0 && r.degeneracy_threshold < 1.0)) {
    return "refine.degeneracy_threshold must be in [0, 1)";
  }
  if (!(r.min_direction_support >= 0.0) || !std::isfinite(r.min_direction_support)) {
    return "refine.min_direction_support must be >= 0 (points)";
  }
  return {};
}

const char* to_string(RegistrationStatus status) {
  return status == RegistrationStatus::converged ? "converged" : "failed";
}

const char* to_string(RegistrationFailure failure) {
  switch (failure) {
    case RegistrationFailure::none:
      return "none";
    case RegistrationFailure::invalid_input:
      return "invalid_input";
    case RegistrationFailure::too_few_correspondences:
      return "too_few_correspondences";
    case RegistrationFailure::low_inlier_ratio:
      return "low_inlier_ratio";
    case RegistrationFailure::degenerate:
      return "degenerate";
    case RegistrationFailure::not_converged:
      return "not_converged";
    case RegistrationFailure::solver_failure:
      return "solver_failure";
  }
  return "unknown";
}

}  // namespace strata::estimation
