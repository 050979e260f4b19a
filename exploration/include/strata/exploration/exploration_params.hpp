#pragma once
/// @file Every parameter of exploration (DESIGN.md section 5), one struct per algorithm.

#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/exploration/candidates.hpp>
#include <strata/exploration/frontier_params.hpp>
#include <strata/exploration/information_gain.hpp>
#include <strata/exploration/travel_costs.hpp>
#include <strata/exploration/utility.hpp>

#include <string>

namespace strata::exploration {

struct ExplorationParams {
  FrontierParams frontier;      ///< Explored / frontier state and cluster size.
  TravelParams travel;          ///< Travel costs (paper eq. 1) and where they start.
  CandidateParams candidates;   ///< Virtual beams, unseen area, sampling.
  GainParams gain;              ///< Information gain (paper eq. 3).
  UtilityParams utility;        ///< alpha (paper eq. 4) and the strategy.
  /// The robot's 3D scan: its pan count and tilt sweep (beams and range are the laser's own).
  /// The gain casts it; the loop scans with it.
  data::TiltScanPattern scan_pattern;
};

/// Empty when usable, otherwise a one-line description of the first bad value, prefixed with
/// the nested struct's name ("candidates.samples must be >= 1, got 0").
std::string validate(const ExplorationParams& params);

}  // namespace strata::exploration
