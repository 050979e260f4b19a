#pragma once
/// @file Every parameter of exploration (DESIGN.md section 5), one struct per algorithm.

#include <Eigen/Core>
#include <limits>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/exploration/candidates.hpp>
#include <strata/exploration/frontier_params.hpp>
#include <strata/exploration/information_gain.hpp>
#include <strata/exploration/travel_costs.hpp>
#include <strata/exploration/utility.hpp>
#include <string>

namespace strata::exploration {

/// A box of the map frame's x and y [m]; the default holds everything.
struct Region {
  double x_min = -std::numeric_limits<double>::infinity();
  double y_min = -std::numeric_limits<double>::infinity();
  double x_max = std::numeric_limits<double>::infinity();
  double y_max = std::numeric_limits<double>::infinity();

  bool contains(const Eigen::Vector2d& xy) const {
    return xy.x() >= x_min && xy.x() <= x_max && xy.y() >= y_min && xy.y() <= y_max;
  }
  /// Holds the whole plane (the default): nothing to filter.
  bool unbounded() const {
    const double inf = std::numeric_limits<double>::infinity();
    return x_min == -inf && y_min == -inf && x_max == inf && y_max == inf;
  }
};

struct ExplorationParams {
  FrontierParams frontier;     ///< Explored / frontier state and cluster size.
  TravelParams travel;         ///< Travel costs (paper eq. 1) and where they start.
  CandidateParams candidates;  ///< Virtual beams, unseen area, sampling.
  GainParams gain;             ///< Information gain (paper eq. 3).
  UtilityParams utility;       ///< alpha (paper eq. 4) and the strategy.
  /// Only frontier patches and candidates inside it count: a site of a larger world explored to
  /// its end (the robot may still drive outside on the way). Default: all the world.
  Region region;
  /// The robot's 3D scan: its pan count and tilt sweep (beams and range are the laser's own).
  /// The gain casts it; the loop scans with it.
  data::TiltScanPattern scan_pattern;
};

/// Empty when usable, otherwise a one-line description of the first bad value, prefixed with
/// the nested struct's name ("candidates.samples must be >= 1, got 0").
std::string validate(const ExplorationParams& params);

}  // namespace strata::exploration
