#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <strata/exploration/scan_rays.hpp>
#include <strata/exploration/travel_costs.hpp>
#include <strata/exploration/viewpoint_selector.hpp>
#include <strata/mapping/parallel_for.hpp>
#include <strata/robot/scan_pattern.hpp>

namespace strata::exploration {
namespace {

std::string prefixed(const char* name, const std::string& problem) {
  return problem.empty() ? problem : std::string(name) + "." + problem;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Heading from the robot to a candidate; the robot's own heading when they coincide.
double heading_to(const Eigen::Isometry3d& T_world_base, const Eigen::Vector3d& target) {
  const Eigen::Vector2d v = target.head<2>() - T_world_base.translation().head<2>();
  if (v.norm() > 1e-6) return std::atan2(v.y(), v.x());
  const Eigen::Vector3d x = T_world_base.linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace

const ExplorationParams& ViewpointSelector::checked(const ExplorationParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("ViewpointSelector: " + problem);
  return params;
}

std::string validate(const ExplorationParams& p) {
  for (const std::string& problem :
       {prefixed("frontier", validate(p.frontier)), prefixed("travel", validate(p.travel)),
        prefixed("candidates", validate(p.candidates)), prefixed("gain", validate(p.gain)),
        prefixed("utility", validate(p.utility))}) {
    if (!problem.empty()) return problem;
  }
  const Region& r = p.region;
  if (std::isnan(r.x_min) || std::isnan(r.y_min) || std::isnan(r.x_max) || std::isnan(r.y_max) ||
      !(r.x_min < r.x_max && r.y_min < r.y_max)) {
    return "region needs x_min < x_max and y_min < y_max";
  }
  if (p.scan_pattern.pan_count < 1) return "scan_pattern.pan_count must be >= 1";
  if (!(p.scan_pattern.tilt_step > 0.0) || !(p.scan_pattern.tilt_max >= p.scan_pattern.tilt_min)) {
    return "scan_pattern needs tilt_step > 0 and tilt_max >= tilt_min";
  }
  return {};
}

ViewpointSelector::ViewpointSelector(const robot::RobotModel& model,
                                     const ExplorationParams& params)
    : model_(model),
      params_(checked(params)),
      gain_(scan_rays(model, params.scan_pattern), params.gain),
      sensor_height_(exploration::sensor_height(model)) {}

std::optional<GainResult> ViewpointSelector::gain_at(const mapping::RaycastGrid& grid,
                                                     const mapping::PatchRef& patch, double yaw) {
  const auto T = standing_pose(grid.map(), patch, yaw, model_);
  if (!T) return std::nullopt;
  return gain_.evaluate(grid, *T);
}

void ViewpointSelector::exclude_near(std::vector<Exclusion> discs) {
  for (const Exclusion& e : discs) {
    if (!(e.radius >= 0.0) || !std::isfinite(e.radius) || !e.point.allFinite()) {
      throw std::invalid_argument(
          "ViewpointSelector::exclude_near: a disc needs a finite point and radius >= 0");
    }
  }
  excluded_ = std::move(discs);
}

void ViewpointSelector::keep_inside_region(const mapping::MlsMap& map,
                                           FrontierClusters& clusters) const {
  const Region& region = params_.region;
  if (region.unbounded()) return;
  std::vector<FrontierCluster> kept;
  for (FrontierCluster& c : clusters.clusters) {
    const std::size_t before = c.patches.size();
    c.patches.erase(std::remove_if(c.patches.begin(), c.patches.end(),
                                   [&](const mapping::PatchRef& p) {
                                     return !region.contains(map.cell_center(p.cell));
                                   }),
                    c.patches.end());
    // What is left of a cluster the border cuts is a cluster of its own: below the minimum
    // size it goes as any small cluster does (DESIGN.md 5).
    if (static_cast<int>(c.patches.size()) < params_.frontier.min_frontier_cluster) {
      c.patches.clear();
    }
    clusters.dropped_patches += before - c.patches.size();
    if (c.patches.empty()) {
      ++clusters.dropped_clusters;
    } else {
      kept.push_back(std::move(c));
    }
  }
  clusters.clusters = std::move(kept);
}

void ViewpointSelector::drop_excluded(CandidateSet& set) const {
  const Region& region = params_.region;
  if (excluded_.empty() && region.unbounded()) return;
  std::vector<Candidate> kept;
  kept.reserve(set.candidates.size());
  for (Candidate& c : set.candidates) {
    const Eigen::Vector3d ground = c.sensor - Eigen::Vector3d(0.0, 0.0, sensor_height_);
    bool near = !region.contains(ground.head<2>());
    for (const Exclusion& e : excluded_) {
      const Eigen::Vector3d& p = e.point;
      if ((p.head<2>() - ground.head<2>()).squaredNorm() <= e.radius * e.radius &&
          std::abs(p.z() - ground.z()) < 0.5) {
        near = true;
        break;
      }
    }
    if (near) {
      ++set.stats.excluded;
    } else {
      kept.push_back(std::move(c));
    }
  }
  set.candidates = std::move(kept);
}

// The sample, each candidate confirmed (line of sight, unseen area) and judged admissible as
// it is drawn: in the seeded random order until `samples` pass; for nearest-frontier in order
// of travel cost until one passes. Confirmation runs in parallel over batches of draws; the
// admissibility test (a footprint test on the planner's map) runs in draw order.
std::vector<std::size_t> ViewpointSelector::draw_sample(const mapping::RaycastGrid& grid,
                                                        const ExplorationLayer& layer,
                                                        CandidateSet& set, bool nearest,
                                                        std::uint64_t seed) const {
  std::vector<Candidate>& cands = set.candidates;
  std::vector<std::size_t> order(cands.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (nearest) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return cands[a].travel_cost < cands[b].travel_cost;
    });
  }
  const std::size_t want = nearest ? 1 : static_cast<std::size_t>(params_.candidates.samples);
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> picked;
  // Batches double (up to 256) while they yield nothing: late in a run nearly every candidate
  // sees too little, and thousands of batches of 16 spent their time starting threads and
  // waiting for the slower half. The draw order, and so the sample, is the same.
  std::size_t batch = 16;
  std::vector<CandidateCheck> checks;
  for (std::size_t begin = 0, end = 0; begin < order.size() && picked.size() < want; begin = end) {
    end = std::min(order.size(), begin + batch);
    checks.resize(end - begin);
    const std::size_t picked_before = picked.size();
    if (!nearest) {  // partial Fisher-Yates over this batch's places
      for (std::size_t i = begin; i < end; ++i) {
        std::swap(order[i], order[i + static_cast<std::size_t>(rng() % (order.size() - i))]);
      }
    }
    if (!set.confirmed) {
      // Handed out one by one as threads become free: candidates differ in cost (no line of
      // sight ends a check early; too little unseen area takes all of its rays).
      mapping::parallel_for_dynamic(end - begin, [&](std::size_t k) {
        checks[k] = confirm_candidate(grid, layer, cands[order[begin + k]], params_.candidates);
      });
    }
    for (std::size_t i = begin; i < end && picked.size() < want; ++i) {
      const CandidateCheck check = set.confirmed ? CandidateCheck::kept : checks[i - begin];
      count_check(check, set.stats);
      if (check != CandidateCheck::kept) continue;
      if (admissible_ && !admissible_(cands[order[i]])) {
        ++set.stats.inadmissible;
        continue;
      }
      picked.push_back(order[i]);
    }
    if (picked.size() == picked_before) batch = std::min<std::size_t>(256, 2 * batch);
  }
  std::sort(picked.begin(), picked.end());
  return picked;
}

Decision ViewpointSelector::decide(const mapping::MlsMap& map, const ExplorationLayer& layer,
                                   const mapping::TraversabilityMap& traversability,
                                   const Eigen::Isometry3d& T_world_base, std::uint64_t decision,
                                   const planning::PatchGraph* graph) {
  if (!T_world_base.matrix().allFinite()) {
    throw std::invalid_argument("ViewpointSelector::decide: the robot pose is not finite");
  }
  const auto t_start = std::chrono::steady_clock::now();
  Decision out;

  auto t0 = std::chrono::steady_clock::now();
  out.frontiers = cluster_frontiers(map, layer, params_.frontier);
  keep_inside_region(map, out.frontiers);
  out.seconds.frontiers = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  const Eigen::Vector3d ground = T_world_base * Eigen::Vector3d(0.0, 0.0, model_.ground_z());
  const std::optional<TravelCosts> costs =
      compute_travel_costs(map, traversability, ground, params_.travel, graph);
  out.seconds.travel = seconds_since(t0);
  if (!costs) {
    out.seconds.total = seconds_since(t_start);
    return out;
  }
  out.start = costs->start();

  t0 = std::chrono::steady_clock::now();
  const mapping::RaycastGrid grid(map);
  out.candidates = find_candidates(grid, layer, out.frontiers, traversability, *costs,
                                   sensor_height_, params_.candidates);
  drop_excluded(out.candidates);
  out.seconds.candidates = seconds_since(t0);
  if (out.candidates.candidates.empty()) {
    out.seconds.total = seconds_since(t_start);
    return out;
  }

  // Evaluation: for nearest-frontier the cheapest candidate that passes the checks (Yamauchi:
  // the cheapest of all), otherwise the gain and cost of a uniform sample.
  t0 = std::chrono::steady_clock::now();
  const bool nearest = params_.utility.strategy == Strategy::nearest_frontier;
  const std::uint64_t seed = params_.candidates.seed + 0x9E3779B97F4A7C15ull * decision;
  const std::vector<std::size_t> picked = draw_sample(grid, layer, out.candidates, nearest, seed);
  out.seconds.confirm = seconds_since(t0);
  const std::vector<Candidate>& cands = out.candidates.candidates;
  if (picked.empty()) {
    out.seconds.total = seconds_since(t_start);
    return out;
  }
  t0 = std::chrono::steady_clock::now();
  for (const std::size_t i : picked) {
    Evaluation e;
    e.candidate = i;
    e.cost = cands[i].travel_cost;
    if (!nearest) {
      const auto g = gain_at(grid, cands[i].patch, heading_to(T_world_base, cands[i].sensor));
      e.gain = g ? g->gain : 0.0;
    }
    out.evaluated.push_back(e);
  }
  out.chosen = score(out.evaluated, strategy_alpha(params_.utility));
  const Candidate& best = cands[out.evaluated[*out.chosen].candidate];
  const double yaw = heading_to(T_world_base, best.sensor);
  if (nearest) {
    const auto g = gain_at(grid, best.patch, yaw);
    out.evaluated[*out.chosen].gain = g ? g->gain : 0.0;
  }
  out.seconds.gain = seconds_since(t0);
  out.T_world_goal =
      standing_pose(map, best.patch, yaw, model_).value_or(Eigen::Isometry3d::Identity());
  out.path = costs->path(best.patch);
  out.seconds.total = seconds_since(t_start);
  return out;
}

}  // namespace strata::exploration
