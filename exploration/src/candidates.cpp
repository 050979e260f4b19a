#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>
#include <strata/exploration/candidates.hpp>
#include <strata/mapping/parallel_for.hpp>
#include <strata/mapping/patch_math.hpp>
#include <strata/mapping/raycast.hpp>
#include <unordered_set>

namespace strata::exploration {
namespace {

using mapping::CellIndex;
using mapping::PatchRef;

std::uint64_t cell_key(CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

// Candidate order: tile key, then cell, then level (deterministic, whatever the beams' order).
struct RefLess {
  int log2;
  bool operator()(const PatchRef& a, const PatchRef& b) const {
    const std::uint64_t ta = mapping::tile_key({a.cell.x >> log2, a.cell.y >> log2});
    const std::uint64_t tb = mapping::tile_key({b.cell.x >> log2, b.cell.y >> log2});
    if (ta != tb) return ta < tb;
    if (a.cell.y != b.cell.y) return a.cell.y < b.cell.y;
    if (a.cell.x != b.cell.x) return a.cell.x < b.cell.x;
    return a.index < b.index;
  }
};

Eigen::Vector3d top_of(const mapping::RaycastGrid& grid, const PatchRef& ref) {
  const Eigen::Vector2d c = grid.map().cell_center(ref.cell);
  return {c.x(), c.y(), grid.patches(ref.cell)[ref.index].mean};
}

// A free line from the sensor position to the frontier patch's cell centre at its view height
// (frontier_view_height): nothing is hit before it, or what is hit is the frontier's own cell.
bool line_of_sight(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                   const Eigen::Vector3d& sensor, const PatchRef& frontier) {
  const Eigen::Vector2d xy = grid.map().cell_center(frontier.cell);
  const Eigen::Vector3d target(xy.x(), xy.y(),
                               frontier_view_height(grid.map(), layer, frontier) + 0.02);
  const Eigen::Vector3d v = target - sensor;
  const double dist = v.norm();
  if (!(dist > 1e-9)) return true;
  const mapping::RaycastResult r = grid.cast(sensor, v, dist);
  return !r.hit || r.hit->cell == frontier.cell ||
         r.hit->distance >= dist - 0.5 * grid.map().resolution();
}

// A patch that is not explored and that a scan would still improve: its entropy is above the
// threshold, or a cell around it is unknown (a scan can give it the neighbour it lacks). One
// that lacks only neighbours in cells that hold other levels (beside a wall) no scan improves;
// the stagnation rule makes it explored. A surface whose top is unknown (mapping::top_unknown),
// explored or not, only a sensor above it improves.
bool improvable(const mapping::MlsMap& map, const ExplorationLayer& layer,
                const mapping::PatchRef& ref, double sensor_z) {
  if (mapping::top_unknown(map, ref)) return sensor_z > map.patches(ref.cell)[ref.index].mean;
  if (layer.state(ref) == PatchState::explored) return false;
  if (mapping::patch_entropy(map.patches(ref.cell)[ref.index].variance) >=
      layer.params().explored_entropy) {
    return true;
  }
  for (const auto& [dx, dy] : mapping::kNeighbourOffsets) {
    if (map.patches({ref.cell.x + dx, ref.cell.y + dy}).empty()) return true;
  }
  return false;
}

// Distinct cells the downward fan from `sensor` over `ground` brings news of, counted up to
// `needed`: the cell of each ray's hit when its patch is improvable, and the unknown cells
// the ray crosses, in its order up to the first one it crosses deeper than unseen_depth below
// the ground (that one included); its height over a cell is taken where it passes closest to
// the cell's centre.
std::size_t unseen_cells(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                         const Eigen::Vector3d& sensor, double ground, const CandidateParams& p,
                         std::size_t needed, std::vector<CellIndex>& cells) {
  const mapping::MlsMap& map = grid.map();
  mapping::RaycastParams rp;
  rp.max_range = p.unseen_range;
  const double floor_z = ground - p.unseen_depth;
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(std::min<std::size_t>(2 * needed, 4096));
  for (const double el : p.unseen_elevations) {
    const double horizontal = std::cos(el), slope = std::tan(el);
    for (int a = 0; a < p.unseen_azimuths; ++a) {
      const double az = 2.0 * M_PI * a / p.unseen_azimuths;
      const Eigen::Vector2d dxy(std::cos(az), std::sin(az));
      const Eigen::Vector3d d(horizontal * dxy.x(), horizontal * dxy.y(), std::sin(el));
      // The grid's walk jumps the known blocks; only a ray that crosses unknown cells (2.6 % of
      // them over an indoor run) is walked again cell by cell to name them: the same hit and
      // cells, up to a ray through a cell corner. Confirmation took 21 % less time for it.
      const mapping::RaycastResult quick = grid.cast(sensor, d, p.unseen_range);
      cells.clear();
      const mapping::RaycastResult r =
          quick.unknown_cells == 0 ? quick : mapping::raycast(map, sensor, d, rp, &cells);
      if (r.hit && improvable(map, layer, {r.hit->cell, r.hit->patch}, sensor.z())) {
        seen.insert(cell_key(r.hit->cell));
        if (seen.size() >= needed) return seen.size();
      }
      for (const CellIndex c : cells) {
        seen.insert(cell_key(c));
        if (seen.size() >= needed) return seen.size();
        const double along = std::max(0.0, (map.cell_center(c) - sensor.head<2>()).dot(dxy));
        if (sensor.z() + slope * along < floor_z) break;
      }
    }
  }
  return seen.size();
}

}  // namespace

std::string validate(const CandidateParams& p) {
  if (p.beam_azimuths < 1)
    return "beam_azimuths must be >= 1, got " + std::to_string(p.beam_azimuths);
  if (p.beam_elevations.empty()) return "beam_elevations must not be empty";
  for (const double e : p.beam_elevations) {
    if (!(std::abs(e) < M_PI / 2))
      return "beam_elevations must lie in (-pi/2, pi/2) rad, got " + std::to_string(e);
  }
  if (!(p.min_beam_distance >= 0.0) || !(p.max_beam_distance > p.min_beam_distance) ||
      !std::isfinite(p.max_beam_distance)) {
    return "need 0 <= min_beam_distance < max_beam_distance (finite) [m], got " +
           std::to_string(p.min_beam_distance) + " and " + std::to_string(p.max_beam_distance);
  }
  if (!(p.sensor_height_tolerance > 0.0) || !std::isfinite(p.sensor_height_tolerance)) {
    return "sensor_height_tolerance must be > 0 m, got " +
           std::to_string(p.sensor_height_tolerance);
  }
  if (p.frontier_stride < 1)
    return "frontier_stride must be >= 1, got " + std::to_string(p.frontier_stride);
  if (!(p.min_unseen_area >= 0.0) || !std::isfinite(p.min_unseen_area)) {
    return "min_unseen_area must be >= 0 m^2, got " + std::to_string(p.min_unseen_area);
  }
  if (p.unseen_azimuths < 1)
    return "unseen_azimuths must be >= 1, got " + std::to_string(p.unseen_azimuths);
  if (p.unseen_elevations.empty()) return "unseen_elevations must not be empty";
  for (const double e : p.unseen_elevations) {
    if (!(std::abs(e) <= M_PI / 2))
      return "unseen_elevations must lie in [-pi/2, pi/2] rad, got " + std::to_string(e);
  }
  if (!(p.unseen_range > 0.0) || !std::isfinite(p.unseen_range)) {
    return "unseen_range must be > 0 m, got " + std::to_string(p.unseen_range);
  }
  if (!(p.unseen_depth >= 0.0)) {
    return "unseen_depth must be >= 0 m, got " + std::to_string(p.unseen_depth);
  }
  if (p.samples < 1) return "samples must be >= 1, got " + std::to_string(p.samples);
  return {};
}

CandidateSet find_candidates(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                             const FrontierClusters& clusters,
                             const mapping::TraversabilityMap& traversability,
                             const TravelCosts& costs, double sensor_height,
                             const CandidateParams& p) {
  const std::string problem = validate(p);
  if (!problem.empty()) throw std::invalid_argument("find_candidates: " + problem);
  if (!std::isfinite(sensor_height)) {
    throw std::invalid_argument("find_candidates: sensor_height must be finite, got " +
                                std::to_string(sensor_height));
  }
  const mapping::MlsMap& map = grid.map();
  const double res = map.resolution();
  const float tol = static_cast<float>(p.sensor_height_tolerance);
  CandidateSet out;

  // Virtual beams from the frontier patches, the sources in parallel, each listing what its
  // beams found; merged in source order below, so the result does not depend on the threads.
  std::vector<Eigen::Vector3d> dirs;
  for (const double el : p.beam_elevations) {
    for (int a = 0; a < p.beam_azimuths; ++a) {
      const double az = 2.0 * M_PI * a / p.beam_azimuths;
      dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
  std::vector<std::pair<PatchRef, std::size_t>> sources;  // (frontier patch, cluster)
  for (std::size_t k = 0; k < clusters.clusters.size(); ++k) {
    const std::vector<PatchRef>& patches = clusters.clusters[k].patches;
    for (std::size_t s = 0; s < patches.size(); s += static_cast<std::size_t>(p.frontier_stride)) {
      sources.push_back({patches[s], k});
    }
  }
  out.stats.sources = sources.size();
  out.stats.beams = sources.size() * dirs.size();
  std::vector<std::vector<PatchRef>> hits(sources.size());
  const auto heights = map.height_bounds();
  const double z_low = heights ? heights->first + sensor_height - tol : 0.0;
  const double z_high = heights ? heights->second + sensor_height + tol : 0.0;
  mapping::parallel_for(
      sources.size(),
      [&](std::size_t i) {
        // Just above the frontier's view height, so that the beam does not hit the patch it leaves.
        const Eigen::Vector2d xy = map.cell_center(sources[i].first.cell);
        const Eigen::Vector3d from(xy.x(), xy.y(),
                                   frontier_view_height(map, layer, sources[i].first) + 0.02);
        for (const Eigen::Vector3d& d : dirs) {
          // No unknown cells to count: the walk ends at the first hit or where none is possible.
          const mapping::RaycastResult r = grid.cast(from, d, p.max_beam_distance, 0.0);
          // Where the sensor height above some patch top of the map can match the beam's height.
          double t_begin = p.min_beam_distance,
                 t_end = r.hit ? r.hit->distance : p.max_beam_distance;
          if (std::abs(d.z()) > 1e-9) {
            const double ta = (z_low - from.z()) / d.z(), tb = (z_high - from.z()) / d.z();
            t_begin = std::max(t_begin, std::min(ta, tb));
            t_end = std::min(t_end, std::max(ta, tb));
          }
          CellIndex last{std::numeric_limits<std::int32_t>::min(), 0};
          for (double t = t_begin; t < t_end; t += res) {
            const Eigen::Vector3d x = from + t * d;
            const CellIndex c = map.cell_at(x.x(), x.y());
            if (c == last) continue;
            last = c;
            // mapping::closest_level, inline: the patch whose top is closest to the ground the
            // sensor would stand on here, within the tolerance (ties: the higher).
            const mapping::PatchRange patches = grid.patches(c);
            const float ground = static_cast<float>(x.z() - sensor_height);
            int level = -1;
            float best = tol;
            for (int j = 0; j < patches.size(); ++j) {
              const float dz = std::abs(patches[j].mean - ground);
              if (dz <= best) {
                best = dz;
                level = j;
              }
            }
            if (level < 0) continue;
            const PatchRef ref{c, level};
            const auto t_ref = traversability.value(ref);
            if (!t_ref || *t_ref <= 0.0f || !costs.reachable(ref)) continue;
            hits[i].push_back(ref);
          }
        }
      },
      8);
  std::map<PatchRef, Candidate, RefLess> found(RefLess{map.tile_log2()});
  for (std::size_t i = 0; i < sources.size(); ++i) {
    for (const PatchRef& ref : hits[i]) {
      Candidate& c = found[ref];
      ++c.beams;
      if (c.found_from.empty() || !(c.found_from.back().first == sources[i].first)) {
        c.found_from.push_back(sources[i]);
      }
    }
  }
  out.stats.merged = found.size();
  out.candidates.reserve(found.size());
  for (auto& [ref, c] : found) {
    c.patch = ref;
    c.sensor = top_of(grid, ref) + Eigen::Vector3d(0, 0, sensor_height);
    c.travel_cost = *costs.cost(ref);
    out.candidates.push_back(std::move(c));
  }
  return out;
}

CandidateCheck confirm_candidate(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                                 Candidate& c, const CandidateParams& p) {
  bool visible = false;
  for (const auto& [frontier, cluster] : c.found_from) {
    if (line_of_sight(grid, layer, c.sensor, frontier)) {
      c.frontier = frontier;
      c.cluster = cluster;
      visible = true;
      break;
    }
  }
  if (!visible) return CandidateCheck::no_line_of_sight;
  const double cell_area = grid.map().resolution() * grid.map().resolution();
  const auto needed = static_cast<std::size_t>(std::ceil(p.min_unseen_area / cell_area - 1e-9));
  std::vector<CellIndex> scratch;
  const double ground = grid.map().patches(c.patch.cell)[c.patch.index].mean;
  const std::size_t unseen =
      needed == 0 ? 0 : unseen_cells(grid, layer, c.sensor, ground, p, needed, scratch);
  c.unseen_area = static_cast<double>(unseen) * cell_area;
  return unseen < needed ? CandidateCheck::too_little_unseen : CandidateCheck::kept;
}

void count_check(CandidateCheck check, CandidateStats& stats) {
  stats.no_line_of_sight += check == CandidateCheck::no_line_of_sight;
  stats.too_little_unseen += check == CandidateCheck::too_little_unseen;
}

CandidateSet generate_candidates(const mapping::RaycastGrid& grid, const ExplorationLayer& layer,
                                 const FrontierClusters& clusters,
                                 const mapping::TraversabilityMap& traversability,
                                 const TravelCosts& costs, double sensor_height,
                                 const CandidateParams& p) {
  CandidateSet out =
      find_candidates(grid, layer, clusters, traversability, costs, sensor_height, p);
  // Line of sight from each candidate's own sensor position, then its unseen area, in parallel.
  std::vector<CandidateCheck> checks(out.candidates.size());
  mapping::parallel_for(
      out.candidates.size(),
      [&](std::size_t i) { checks[i] = confirm_candidate(grid, layer, out.candidates[i], p); }, 8);
  std::vector<Candidate> kept;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    count_check(checks[i], out.stats);
    if (checks[i] == CandidateCheck::kept) kept.push_back(std::move(out.candidates[i]));
  }
  out.candidates = std::move(kept);
  out.confirmed = true;
  return out;
}

std::vector<std::size_t> sample_candidates(std::size_t n, std::size_t count, std::uint64_t seed) {
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  if (n <= count) return idx;
  // Partial Fisher-Yates with a fixed generator: the same seed gives the same sample anywhere.
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng() % (n - i));
    std::swap(idx[i], idx[j]);
  }
  idx.resize(count);
  std::sort(idx.begin(), idx.end());
  return idx;
}

}  // namespace strata::exploration
