#pragma once
/// @file Candidate viewpoints from virtual beams cast from the frontier patches (DESIGN.md
/// section 5, paper section 3.1).

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/exploration/frontier_clusters.hpp>
#include <strata/exploration/travel_costs.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/raycast_grid.hpp>
#include <strata/mapping/traversability.hpp>
#include <string>
#include <utility>
#include <vector>

namespace strata::exploration {

struct CandidateParams {
  /// Virtual beams per frontier patch: this many azimuths, equally spaced...
  int beam_azimuths = 16;
  /// ...at each of these elevations above the horizontal [rad]. A beam leaves the frontier
  /// patch's top and rises (or falls) towards where the sensor could be: a sensor h above the
  /// ground sees a frontier on its own level d away at atan(h / d) (the Pioneer's 0.48 m: 26 deg
  /// at 1 m, 5 deg at 5 m; so 5, 10, 20 and 35 deg find viewpoints about 5, 2.6, 1.3 and 0.7 m
  /// away on flat ground); negative elevations find viewpoints below a frontier (a deck's edge).
  std::vector<double> beam_elevations = {-10.0 * M_PI / 180, 5.0 * M_PI / 180, 10.0 * M_PI / 180,
                                         20.0 * M_PI / 180, 35.0 * M_PI / 180};
  double min_beam_distance = 0.5;  ///< Closer sensor positions are skipped [m].
  double max_beam_distance = 6.0;  ///< Farther ones too [m].
  /// A patch becomes a candidate when its top plus the sensor height is within this of the
  /// beam's height over its cell [m].
  double sensor_height_tolerance = 0.08;
  /// Every k-th frontier patch of a cluster (in its order) emits beams; 1: all of them.
  /// Neighbouring frontier patches find nearly the same viewpoints, so 2 halves the work for
  /// little loss.
  int frontier_stride = 2;
  /// Candidates from which less unseen area is visible are dropped [m^2] (0.5 m^2: 50 cells of
  /// 0.1 m). Unseen area: the distinct cells a fan of downward rays from the candidate's sensor
  /// position (below: the ground the robot would see) would bring news of, times the cell area:
  /// the unknown cells the rays cross, and the cells of the patches they hit that are not
  /// explored and that a scan would improve: above explored_entropy, or beside an unknown cell
  /// (seen, but too roughly or with gaps around: what coverage still lacks).
  double min_unseen_area = 0.5;
  int unseen_azimuths = 90;  ///< Rays of that fan around the vertical...
  /// ...at each of these elevations [rad], negative: downwards.
  std::vector<double> unseen_elevations = {-3.0 * M_PI / 180, -6.0 * M_PI / 180, -12.0 * M_PI / 180,
                                           -24.0 * M_PI / 180, -40.0 * M_PI / 180};
  double unseen_range = 8.0;  ///< Length of those rays [m].
  /// A ray of that fan stops counting at the first unknown cell it crosses deeper than this
  /// below the candidate's ground [m]: there it would meet the ground it is looking for, had
  /// the cell any. Without it a ray that slips through a gap in the floor runs on beneath the
  /// floor, under the walls, counting unknown cells no scan could see (outside a closed
  /// building, fully explored), and candidates beside every small gap see "unseen area".
  double unseen_depth = 0.25;
  /// Candidates evaluated per decision, sampled uniformly without replacement (all when fewer).
  int samples = 50;
  std::uint64_t seed = 1;  ///< Of that sampling; the loop varies it per decision.
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const CandidateParams& params);

/// A place the robot could scan from.
struct Candidate {
  mapping::PatchRef patch;  ///< The traversable, reachable patch the robot would stand on.
  /// Sensor position: the cell centre at the patch top plus the sensor height, map frame [m].
  Eigen::Vector3d sensor = Eigen::Vector3d::Zero();
  mapping::PatchRef frontier;  ///< A frontier patch in free line of sight from `sensor`.
  std::size_t cluster = 0;     ///< Index of that patch's cluster in FrontierClusters::clusters.
  std::uint32_t beams = 0;     ///< Virtual beams that found this patch (merged per cell and level).
  /// Unseen area visible from `sensor` [m^2], counted until min_unseen_area was reached (so
  /// at least that much; the full figure is not needed).
  double unseen_area = 0.0;
  double travel_cost = 0.0;  ///< T(v): accumulated step cost from the robot (paper eq. 1).
  /// The frontier patches whose beams found this patch, with their clusters, in source order:
  /// those confirm_candidate tries for a line of sight.
  std::vector<std::pair<mapping::PatchRef, std::size_t>> found_from;
};

struct CandidateStats {
  std::size_t sources = 0;            ///< Frontier patches that emitted beams.
  std::size_t beams = 0;              ///< Virtual beams cast.
  std::size_t merged = 0;             ///< Distinct patches the beams found.
  std::size_t no_line_of_sight = 0;   ///< Dropped: no frontier visible from the sensor position.
  std::size_t too_little_unseen = 0;  ///< Dropped: below min_unseen_area.
  std::size_t excluded = 0;           ///< Dropped by the caller (ViewpointSelector::exclude_near).
  std::size_t inadmissible = 0;  ///< Dropped by the caller (ViewpointSelector::set_admissible).
};

struct CandidateSet {
  /// Ordered by tile key, cell and level (deterministic).
  std::vector<Candidate> candidates;
  CandidateStats stats;
  /// Every candidate passed confirm_candidate (generate_candidates); false: found by the beams
  /// only (find_candidates), each still to be confirmed before it is used.
  bool confirmed = false;
};

/// What confirm_candidate found.
enum class CandidateCheck { kept, no_line_of_sight, too_little_unseen };

/// The candidate viewpoints of the frontier `clusters` on `grid`'s map.
///
/// From every frontier patch (every frontier_stride-th of each cluster) virtual beams leave the
/// patch's view height (frontier_view_height) at beam_azimuths x beam_elevations and are cast
/// through the map up to max_beam_distance or their first hit; along the free part (sampled every
/// cell side), a patch in the cell below whose top plus `sensor_height` [m] matches the beam's
/// height (within sensor_height_tolerance) and that is traversable and reachable (finite travel
/// cost) is a candidate. Runs on all hardware threads; the result does not depend on them.
/// Candidates are merged per cell and level; each keeps a frontier patch to which a ray from its
/// own sensor position (the cell centre, not the beam's point) is free, or is dropped; then those
/// seeing less than min_unseen_area of unseen area are dropped. A map with no frontier gives none.
/// `grid` must count unknown cells (the default) and reflect the map `traversability` and
/// `costs` were computed on.
/// @throws std::invalid_argument when validate(params) reports a problem.
CandidateSet generate_candidates(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                                 const FrontierClusters& clusters,
                                 const mapping::TraversabilityMap& traversability,
                                 const TravelCosts& costs, double sensor_height,
                                 const CandidateParams& params = {});

/// The first half of generate_candidates: the patches the beams find, merged, with sensor
/// position and travel cost, none yet checked for line of sight and unseen area. A caller that
/// evaluates only a sample confirms only what it draws (confirm_candidate): a uniform draw that
/// skips the rejected ones is a uniform draw from the kept ones.
CandidateSet find_candidates(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                             const FrontierClusters& clusters,
                             const mapping::TraversabilityMap& traversability,
                             const TravelCosts& costs, double sensor_height,
                             const CandidateParams& params = {});

/// The second half: a frontier patch of c.found_from in free line of sight from c.sensor (set
/// as c.frontier and c.cluster), then at least min_unseen_area of unseen area (c.unseen_area).
CandidateCheck confirm_candidate(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                                 Candidate& c, const CandidateParams& params);
/// Adds a rejection to the stats' counts.
void count_check(CandidateCheck check, CandidateStats& stats);

/// Indices of `count` of `n` candidates drawn uniformly without replacement from `seed` (all of
/// them, in order, when n <= count), sorted.
std::vector<std::size_t> sample_candidates(std::size_t n, std::size_t count, std::uint64_t seed);

}  // namespace strata::exploration
