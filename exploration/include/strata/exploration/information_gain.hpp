#pragma once
/// @file Expected information gain I(v) of a viewpoint (DESIGN.md section 5, paper section 3.2).

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <strata/exploration/scan_rays.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/raycast_grid.hpp>
#include <string>
#include <vector>

namespace strata::exploration {

struct GainParams {
  /// Gain of each unknown cell (holding no patch) a ray crosses before its hit or its end
  /// [nat]. Rewards viewpoints that see unseen space; a first measurement of a patch from 5 m
  /// gains about 0.35 nat, a re-measurement of a well-known patch a few hundredths.
  double unknown_cell_gain = 0.1;
  /// An unknown cell counts where the ray crosses it within this height of the viewpoint's
  /// ground [m]: there a surface near the robot's level would be seen, while a ray far above
  /// (or below) an unknown cell tells nothing about it. Without the band, under an open sky the
  /// rays that clear the walls count every cell beyond them up to the laser's range, and the
  /// middle of a fully explored room gains some 50 times what re-measuring it is worth (see
  /// information_gain_test). Infinity gives DESIGN.md's literal rule (every unknown cell a ray
  /// crosses).
  double unknown_band = 2.0;
  /// sigma_m^2(range) of the simulated measurements: the noise the scans are inserted with
  /// (mapping::InsertParams::noise).
  mapping::SensorNoise noise;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const GainParams& params);

struct GainResult {
  double gain = 0.0;              ///< I(v) = patch_gain + unknown_gain [nat].
  double patch_gain = 0.0;        ///< Sum over the rays that hit a patch of H(p) - H(p | m) [nat].
  double unknown_gain = 0.0;      ///< unknown_cell_gain times unknown_cells [nat].
  std::size_t rays = 0;           ///< Rays cast.
  std::size_t hits = 0;           ///< Rays that hit a patch within the laser's range.
  std::size_t patches = 0;        ///< Distinct patches hit.
  std::size_t unknown_cells = 0;  ///< Unknown cells crossed, summed over the rays.
};

/// Casts the robot's full scan pattern from a pose and sums the information it would bring.
///
/// Each ray that hits a patch (at a range within the laser's [min_range, max_range]) adds a
/// simulated measurement with the range-dependent variance sigma_m^2 to a scratch copy of that
/// patch's variance (Kalman update) and contributes H(p) - H(p | m) (paper eq. 3) computed on
/// that scratch copy, so that the k-th ray on a patch gains what a k-th measurement would (a
/// surface whose top is unknown, mapping::top_unknown, hit from above starts from a variance of
/// kThinPatchDepth^2: the ray measures its top, not the underside the map holds); each
/// unknown cell a ray crosses (within unknown_band of the ground) adds unknown_cell_gain; rays
/// that hit nothing and cross no unknown cell give 0. I(v) is the sum over all rays.
///
/// Holds the rays and per-call buffers (no allocation per ray); not thread-safe, but evaluate()
/// itself runs the rays on all hardware threads.
class GainEvaluator {
 public:
  /// @throws std::invalid_argument when validate(params) reports a problem or there are no rays.
  explicit GainEvaluator(ScanRays rays, const GainParams& params = {});

  /// I(v) of a scan with the robot at T_world_base (map frame), cast through `grid` (which must
  /// count unknown cells, as RaycastParams does by default) up to the laser's max range.
  /// @throws std::invalid_argument when the grid does not count unknown cells or the pose is not
  /// finite.
  GainResult evaluate(const mapping::RaycastGrid& grid, const Eigen::Isometry3d& T_world_base);

  const ScanRays& rays() const { return rays_; }
  const GainParams& params() const { return params_; }

 private:
  struct RayOutcome {
    std::int32_t patch;     // dense patch id of the hit, -1 for none
    float variance;         // of the patch hit [m^2]
    float var_m;            // of the simulated measurement [m^2]
    std::uint32_t unknown;  // unknown cells crossed
  };
  ScanRays rays_;
  GainParams params_;
  std::vector<RayOutcome> outcome_;
  std::vector<double> information_;  // per patch id: sum of 1 / sigma_m^2; zero between calls
  std::vector<float> variance_;      // per patch id, where information_ is non-zero
  std::vector<std::uint32_t> touched_;
};

}  // namespace strata::exploration
