#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/exploration/information_gain.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/parallel_for.hpp>
#include <vector>

namespace strata::exploration {
namespace {

// Prior variance of a top seen only from below [m^2]: (mapping::kThinPatchDepth)^2.
constexpr float kUnknownTopVariance = mapping::kThinPatchDepth * mapping::kThinPatchDepth;

}  // namespace

std::string validate(const GainParams& p) {
  if (!(p.unknown_cell_gain >= 0.0) || !std::isfinite(p.unknown_cell_gain)) {
    return "unknown_cell_gain must be >= 0 nat, got " + std::to_string(p.unknown_cell_gain);
  }
  if (!(p.unknown_band > 0.0))
    return "unknown_band must be > 0 m, got " + std::to_string(p.unknown_band);
  if (!(p.noise.sigma_range > 0.0) || !std::isfinite(p.noise.sigma_range)) {
    return "noise.sigma_range must be > 0 m, got " + std::to_string(p.noise.sigma_range);
  }
  if (!(p.noise.sigma_angle >= 0.0) || !std::isfinite(p.noise.sigma_angle)) {
    return "noise.sigma_angle must be >= 0 rad, got " + std::to_string(p.noise.sigma_angle);
  }
  return {};
}

GainEvaluator::GainEvaluator(ScanRays rays, const GainParams& params)
    : rays_(std::move(rays)), params_(params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("GainEvaluator: " + problem);
  if (rays_.size() == 0 || rays_.origin.size() != rays_.size()) {
    throw std::invalid_argument("GainEvaluator: the scan has no rays");
  }
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    // Cast as they are (RaycastGrid::cast_unit), so checked here, not in the threads.
    if (!(std::abs(rays_.direction[i].cast<double>().squaredNorm() - 1.0) <= 1e-6) ||
        !rays_.origin[i].allFinite()) {
      throw std::invalid_argument("GainEvaluator: ray " + std::to_string(i) +
                                  " needs a finite origin and a direction of unit length");
    }
  }
  outcome_.resize(rays_.size());
}

GainResult GainEvaluator::evaluate(const mapping::RaycastGrid& grid,
                                   const Eigen::Isometry3d& T_world_base) {
  if (!grid.params().count_unknown) {
    throw std::invalid_argument("GainEvaluator::evaluate: the grid must count unknown cells");
  }
  if (!T_world_base.matrix().allFinite()) {
    throw std::invalid_argument("GainEvaluator::evaluate: the pose is not finite");
  }
  const Eigen::Matrix3d R = T_world_base.linear();
  const Eigen::Vector3d translation = T_world_base.translation();
  const double min_range = rays_.min_range, max_range = rays_.max_range;
  const mapping::SensorNoise noise = params_.noise;
  const double ground = (T_world_base * Eigen::Vector3d(0.0, 0.0, rays_.ground_z)).z();
  const double band_top = ground + params_.unknown_band,
               band_bottom = ground - params_.unknown_band;

  // The rays, in parallel: each writes its own outcome. Chunks are handed out as threads become
  // free, since rays differ in cost by direction (and a busy machine slows one thread).
  const auto cast_ray = [&](std::size_t i) {
    const Eigen::Vector3d o = R * rays_.origin[i].cast<double>() + translation;
    const Eigen::Vector3d d = R * rays_.direction[i].cast<double>();
    // Where the ray leaves the height band in which unknown cells count (it starts inside).
    double unknown_range = max_range;
    if (d.z() > 1e-12)
      unknown_range = std::min(max_range, std::max(0.0, (band_top - o.z()) / d.z()));
    if (d.z() < -1e-12)
      unknown_range = std::min(max_range, std::max(0.0, (band_bottom - o.z()) / d.z()));
    const mapping::RaycastResult r = grid.cast_unit(o, d, max_range, unknown_range);
    RayOutcome& out = outcome_[i];
    out.patch = -1;
    out.unknown = r.unknown_cells;
    if (r.hit) {
      if (r.hit->distance < min_range) {  // the laser reports nothing this close
        out.unknown = 0;
        return;
      }
      out.patch = static_cast<std::int32_t>(r.hit_patch_id);
      out.variance = r.hit_patch->variance;
      // A surface whose top is unknown, hit from above: the ray measures a top the map does not
      // hold, known only to lie somewhere within a slab's depth above the underside, so its
      // prior is that, not the underside's variance.
      if (r.hit_patch->top_seen_from_below() && o.z() > r.hit_patch->mean &&
          mapping::top_unknown(grid.map(), {r.hit->cell, r.hit->patch})) {
        out.variance = kUnknownTopVariance;
      }
      out.var_m = static_cast<float>(noise.variance(r.hit->distance));
    }
  };
  mapping::parallel_for_dynamic(rays_.size(), cast_ray, 512);

  // Sum of the per-ray gains. Sequential Kalman updates of a patch's scratch variance,
  //   1 / var_k = 1 / var_{k-1} + 1 / var_m,k,
  // make the per-ray gains H(var_{k-1}) - H(var_k) (paper eq. 3, H from eq. 2) telescope to
  // 0.5 log(var_0 / var_n) = 0.5 log(1 + var_0 sum_k 1 / var_m,k): the same total in any order.
  if (information_.size() != grid.patch_count()) {
    information_.assign(grid.patch_count(), 0.0);
    variance_.assign(grid.patch_count(), 0.0f);
  }
  GainResult g;
  g.rays = rays_.size();
  for (const RayOutcome& out : outcome_) {
    g.unknown_cells += out.unknown;
    if (out.patch < 0) continue;
    ++g.hits;
    const auto id = static_cast<std::size_t>(out.patch);
    if (information_[id] == 0.0) {
      touched_.push_back(static_cast<std::uint32_t>(id));
      variance_[id] = out.variance;
    }
    information_[id] += 1.0 / static_cast<double>(out.var_m);
  }
  for (const std::uint32_t id : touched_) {
    g.patch_gain +=
        0.5 * std::log1p(static_cast<double>(variance_[id]) * information_[id]);  // eq. (3)
    information_[id] = 0.0;
  }
  g.patches = touched_.size();
  touched_.clear();
  g.unknown_gain = params_.unknown_cell_gain * static_cast<double>(g.unknown_cells);
  g.gain = g.patch_gain + g.unknown_gain;
  return g;
}

}  // namespace strata::exploration
