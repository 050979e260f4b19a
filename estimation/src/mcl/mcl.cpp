#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/terrain_pose.hpp>
#include <strata/mapping/cell_region.hpp>
#include <strata/mapping/parallel_for.hpp>

#include "endpoint_distance.hpp"

namespace strata::estimation {
namespace {

double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

// Weighted (x, y, yaw) statistics of a particle set; yaw by circular mean.
struct CloudStats {
  double x = 0, y = 0, yaw = 0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

CloudStats cloud_stats(const std::vector<Particle>& ps) {
  CloudStats s;
  double sw = 0, sc = 0, ss = 0;
  for (const Particle& p : ps) {
    s.x += p.weight * p.x;
    s.y += p.weight * p.y;
    sc += p.weight * std::cos(p.yaw);
    ss += p.weight * std::sin(p.yaw);
    sw += p.weight;
  }
  if (sw <= 0) return s;
  s.x /= sw;
  s.y /= sw;
  s.yaw = std::atan2(ss, sc);
  for (const Particle& p : ps) {
    const Eigen::Vector3d e(p.x - s.x, p.y - s.y, wrap(p.yaw - s.yaw));
    s.cov += (p.weight / sw) * e * e.transpose();
  }
  return s;
}

}  // namespace

std::string validate(const MclParams& p) {
  if (p.num_particles < 1 || p.global_particles < 1) return "particle counts must be >= 1";
  if (p.max_beams < 1) return "max_beams must be >= 1";
  if (!(p.sigma_hit > 0.0) || !(p.sigma_hit_global > 0.0))
    return "sigma_hit and sigma_hit_global must be > 0 m";
  if (!(p.outlier_probability > 0.0 && p.outlier_probability < 1.0)) {
    return "outlier_probability must be in (0, 1)";
  }
  if (!(p.independent_beams > 0.0)) return "independent_beams must be > 0";
  if (!(p.global_min_ess >= 0.0 && p.global_min_ess <= 1.0))
    return "global_min_ess must be in [0, 1]";
  if (!(p.roughen_xy >= 0.0) || !std::isfinite(p.roughen_xy) || !(p.roughen_yaw >= 0.0) ||
      !std::isfinite(p.roughen_yaw)) {
    return "roughen_xy and roughen_yaw must be finite and >= 0";
  }
  if (!(p.resample_ess_ratio > 0.0 && p.resample_ess_ratio <= 1.0))
    return "resample_ess_ratio must be in (0, 1]";
  if (!(p.alpha_slow > 0.0 && p.alpha_slow < p.alpha_fast && p.alpha_fast <= 1.0)) {
    return "need 0 < alpha_slow < alpha_fast <= 1";
  }
  const OdometryNoise& m = p.motion;
  if (m.rot_per_rot < 0 || m.rot_per_trans < 0 || m.trans_per_trans < 0 || m.trans_per_rot < 0) {
    return "motion noise must be >= 0";
  }
  return {};
}

MonteCarloLocalization::MonteCarloLocalization(const mapping::MlsMap& map,
                                               const mapping::TraversabilityMap* layer,
                                               const MclParams& params)
    : map_(map), layer_(layer), params_(params), rng_(params.seed) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("MonteCarloLocalization: " + problem);
  tracking_table_ = detail::BeamLogLikelihood(params.sigma_hit, params.outlier_probability);
  global_table_ = detail::BeamLogLikelihood(params.sigma_hit_global, params.outlier_probability);
  if (params.update_margin_cells < 0) {
    throw std::invalid_argument("MonteCarloLocalization: update_margin_cells must be >= 0");
  }
  update(map, mapping::full_delta(0, map.revision()));
  if (candidates_.empty()) {
    throw std::invalid_argument(
        "MonteCarloLocalization: the map has no patch a robot could stand on");
  }
}

void MonteCarloLocalization::refresh_cell(mapping::CellIndex c) {
  const std::uint64_t key = mapping::tile_key({c.x, c.y});
  std::vector<Eigen::Vector3f> found;
  const mapping::PatchRange patches = map_.patches(c);
  const Eigen::Vector2d xy = map_.cell_center(c);
  for (int i = 0; i < patches.size(); ++i) {
    if (layer_) {
      // The layer judges a vertical patch by its top (DESIGN.md 3): a deck resting on an
      // abutment, or the lower part of a ramp whose plank merged with the ground under it, is
      // ground the robot can stand on, and global localization must be able to put it there.
      const auto t = layer_->value({c, i});
      if (!t || *t <= 0.0f) continue;
    } else if (patches[i].is_vertical()) {
      continue;  // without the layer a vertical patch is taken for a wall
    }
    found.emplace_back(static_cast<float>(xy.x()), static_cast<float>(xy.y()), patches[i].mean);
  }
  if (found.empty()) {
    candidates_.erase(key);
  } else {
    candidates_[key] = std::move(found);
  }
}

void MonteCarloLocalization::update(const mapping::MlsMap& map, const mapping::MapDelta& delta) {
  if (&map != &map_)
    throw std::invalid_argument("MonteCarloLocalization::update: not the filter's map");
  flat_stale_ = true;
  if (!delta.follows(revision_) || delta.revision != map.revision()) {
    candidates_.clear();
    map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange) { refresh_cell(c); });
    revision_ = map.revision();
    return;
  }
  // Traversability, and with it a patch's candidacy, moves up to its propagation reach.
  for (const mapping::CellIndex c : mapping::dilate_cells(delta.cells, params_.update_margin_cells))
    refresh_cell(c);
  revision_ = map.revision();
}

const std::vector<Eigen::Vector3f>& MonteCarloLocalization::flat_candidates() {
  if (flat_stale_) {
    flat_ = candidates();
    flat_stale_ = false;
  }
  return flat_;
}

std::vector<Eigen::Vector3f> MonteCarloLocalization::candidates() const {
  // In the map's cell order: the same draws for the same map, however it was updated.
  std::vector<Eigen::Vector3f> out;
  map_.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange) {
    const auto it = candidates_.find(mapping::tile_key({c.x, c.y}));
    if (it != candidates_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
  });
  return out;
}

Particle MonteCarloLocalization::random_particle() {
  const std::vector<Eigen::Vector3f>& candidates = flat_candidates();
  if (candidates.empty())
    throw std::logic_error("MonteCarloLocalization: the map has no candidate patch left");
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
  std::uniform_real_distribution<double> jitter(-0.5 * map_.resolution(), 0.5 * map_.resolution());
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  const Eigen::Vector3f& c = candidates[pick(rng_)];
  return {c.x() + jitter(rng_), c.y() + jitter(rng_), yaw(rng_), c.z(), 1.0};
}

void MonteCarloLocalization::init_gaussian(double x, double y, double yaw, double z,
                                           double sigma_xy, double sigma_yaw) {
  std::normal_distribution<double> n(0.0, 1.0);
  particles_.assign(static_cast<std::size_t>(params_.num_particles), {});
  for (Particle& p : particles_) {
    p = {x + sigma_xy * n(rng_), y + sigma_xy * n(rng_), wrap(yaw + sigma_yaw * n(rng_)), z,
         1.0 / params_.num_particles};
  }
  w_slow_ = w_fast_ = 0;
  pending_global_ = pending_local_ = 0;
  recovering_ = false;
}

void MonteCarloLocalization::init_global() {
  particles_.clear();
  for (int i = 0; i < params_.global_particles; ++i) particles_.push_back(random_particle());
  for (Particle& p : particles_) p.weight = 1.0 / params_.global_particles;
  w_slow_ = w_fast_ = 0;
  pending_global_ = pending_local_ = 0;
  recovering_ = false;
}

void MonteCarloLocalization::inject_pending() {
  // Injected before weighting, so that the estimate after an update is the weighted posterior.
  if (pending_global_ > 0) {
    resample(static_cast<std::size_t>(params_.global_particles));
    const auto n =
        static_cast<std::size_t>(pending_global_ * static_cast<double>(particles_.size()));
    std::shuffle(particles_.begin(), particles_.end(), rng_);
    for (std::size_t i = 0; i < n; ++i) particles_[i] = random_particle();
  } else if (pending_local_ > 0) {
    const PoseEstimate e = estimate();
    const Particle best =
        *std::max_element(particles_.begin(), particles_.end(),
                          [](const Particle& a, const Particle& b) { return a.weight < b.weight; });
    resample(particles_.size());
    const auto n =
        static_cast<std::size_t>(pending_local_ * static_cast<double>(particles_.size()));
    std::shuffle(particles_.begin(), particles_.end(), rng_);
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      particles_[i] = {e.x + params_.local_sigma_xy * g(rng_),
                       e.y + params_.local_sigma_xy * g(rng_),
                       wrap(e.yaw + params_.local_sigma_yaw * g(rng_)), best.z, 0.0};
    }
  }
  if (pending_global_ > 0 || pending_local_ > 0) {
    for (Particle& p : particles_) p.weight = 1.0 / static_cast<double>(particles_.size());
  }
  pending_global_ = pending_local_ = 0;
}

void MonteCarloLocalization::predict(const Eigen::Isometry3d& before,
                                     const Eigen::Isometry3d& after) {
  // sample_motion_model_odometry (Probabilistic Robotics, table 5.6).
  const Eigen::Vector3d d = after.translation() - before.translation();
  const double yaw0 = yaw_of(before), yaw1 = yaw_of(after);
  const double trans = std::hypot(d.x(), d.y());
  const double rot1 = trans < 1e-4 ? 0.0 : wrap(std::atan2(d.y(), d.x()) - yaw0);
  const double rot2 = wrap(yaw1 - yaw0 - rot1);
  const OdometryNoise& a = params_.motion;
  const double s_rot1 = a.rot_per_rot * std::abs(rot1) + a.rot_per_trans * trans;
  const double s_trans =
      a.trans_per_trans * trans + a.trans_per_rot * (std::abs(rot1) + std::abs(rot2));
  const double s_rot2 = a.rot_per_rot * std::abs(rot2) + a.rot_per_trans * trans;
  std::normal_distribution<double> n(0.0, 1.0);
  for (Particle& p : particles_) {
    const double r1 = rot1 + s_rot1 * n(rng_);
    const double t = trans + s_trans * n(rng_);
    const double r2 = rot2 + s_rot2 * n(rng_);
    p.x += t * std::cos(p.yaw + r1);
    p.y += t * std::sin(p.yaw + r1);
    p.yaw = wrap(p.yaw + r1 + r2);
    // The level follows continuity: the patch of the new cell nearest the old height.
    if (const auto ref = level_at(map_, p.x, p.y, p.z))
      p.z = map_.patches(ref->cell)[ref->index].mean;
  }
}

double MonteCarloLocalization::log_likelihood(const Particle& p,
                                              const std::vector<Eigen::Vector3f>& beams,
                                              const Eigen::Isometry3d& T_base_sensor, double sigma,
                                              const std::optional<Eigen::Matrix3d>& tilt) const {
  const double floor = std::log(params_.outlier_probability);
  // With a measured tilt the terrain gives only the height: its plane is not fitted.
  std::optional<Eigen::Isometry3d> T_world_base;
  if (!tilt) {
    T_world_base = pose_on_terrain(map_, p.x, p.y, p.yaw, p.z);
  } else if (const auto ref = level_at(map_, p.x, p.y, p.z)) {
    T_world_base.emplace(Eigen::Isometry3d::Identity());
    T_world_base->linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) * *tilt;
    T_world_base->translation() =
        Eigen::Vector3d(p.x, p.y, map_.patches(ref->cell)[ref->index].mean);
  }
  if (!T_world_base) return beams.size() * floor - 50.0;  // off the map: worse than any fit
  const Eigen::Isometry3f T = (*T_world_base * T_base_sensor).cast<float>();
  detail::TileCursor cursor(map_);
  const float thickness = static_cast<float>(params_.horizontal_thickness);
  const detail::BeamLogLikelihood& table =
      sigma == params_.sigma_hit ? tracking_table_ : global_table_;
  double sum = 0.0;
  for (const Eigen::Vector3f& b : beams) {
    sum += table(detail::endpoint_distance(map_, cursor, T * b, thickness, table.cap()));
  }
  return sum;
}

void MonteCarloLocalization::update(const std::vector<Eigen::Vector3f>& points_sensor,
                                    const Eigen::Isometry3d& T_base_sensor,
                                    const std::optional<Eigen::Matrix3d>& measured_tilt) {
  if (particles_.empty())
    throw std::logic_error("MonteCarloLocalization::update: initialise first");
  std::vector<Eigen::Vector3f> beams;
  for (const auto& p : points_sensor) {
    if (p.allFinite()) beams.push_back(p);
  }
  if (beams.empty()) return;  // nothing to weigh by
  if (beams.size() > static_cast<std::size_t>(params_.max_beams)) {
    std::vector<Eigen::Vector3f> sub;
    const double stride = static_cast<double>(beams.size()) / params_.max_beams;
    for (int i = 0; i < params_.max_beams; ++i)
      sub.push_back(beams[static_cast<std::size_t>(i * stride)]);
    beams.swap(sub);
  }
  inject_pending();
  const std::size_t n = particles_.size();
  const double sigma = n > static_cast<std::size_t>(params_.num_particles)
                           ? params_.sigma_hit_global
                           : params_.sigma_hit;
  std::vector<double> ll(n);
  mapping::parallel_for(
      n,
      [&](std::size_t i) {
        ll[i] = log_likelihood(particles_[i], beams, T_base_sensor, sigma, measured_tilt);
      },
      64);

  // Correlated beams: scale the log-likelihood as if only independent_beams were independent.
  const double nb = static_cast<double>(beams.size());
  const double scale = std::min(1.0, params_.independent_beams / nb);
  const double best = *std::max_element(ll.begin(), ll.end());
  const bool global = n > static_cast<std::size_t>(params_.num_particles);
  const double beta = global ? tempered_scale(ll, best, scale) : scale;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    particles_[i].weight *= std::exp(beta * (ll[i] - best));
    total += particles_[i].weight;
  }
  if (!(total > 0.0)) {
    for (Particle& p : particles_) p.weight = 1.0;
    total = static_cast<double>(n);
  }
  double sq = 0.0, score = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    particles_[i].weight /= total;
    sq += particles_[i].weight * particles_[i].weight;
    score +=
        particles_[i].weight * std::exp(ll[i] / nb);  // posterior mean of the per-beam likelihood
  }
  last_likelihood_ = score;

  // Augmented MCL: a short-term average falling below the long-term one means the map no longer
  // explains the scans where the particles are.
  if (w_slow_ == 0.0) {
    w_slow_ = w_fast_ = score;
  } else {
    w_slow_ += params_.alpha_slow * (score - w_slow_);
    w_fast_ += params_.alpha_fast * (score - w_fast_);
  }
  const double ratio = w_fast_ / w_slow_;
  recovering_ = ratio < params_.kidnap_ratio;
  if (recovering_) {
    pending_global_ = 1.0 - ratio;
    w_fast_ = w_slow_;  // the long-term level stays: it says what a good fit looks like
  } else if (ratio < params_.local_ratio) {
    pending_local_ = std::min(0.5, 1.0 - ratio);
  }
  const double ess = 1.0 / sq;
  if (ess < params_.resample_ess_ratio * static_cast<double>(n)) {
    resample(n);
    if (global) roughen();
  }
  // A converged global cloud needs only the tracking count; halving keeps a second basin alive
  // for a few more scans.
  const auto tracking = static_cast<std::size_t>(params_.num_particles);
  if (particles_.size() > tracking && estimate().converged) {
    resample(std::max(tracking, particles_.size() / 2));
  }
}

double MonteCarloLocalization::tempered_scale(const std::vector<double>& ll, double best,
                                              double scale) const {
  const double target = params_.global_min_ess * static_cast<double>(ll.size());
  // Effective particles (sum w)^2 / sum w^2 after weighting by exp(beta (ll - best)); it falls
  // as beta grows, so bisection finds the largest beta that keeps `target` of them.
  const auto ess_at = [&](double beta) {
    double s1 = 0.0, s2 = 0.0;
    for (std::size_t i = 0; i < ll.size(); ++i) {
      const double w = particles_[i].weight * std::exp(beta * (ll[i] - best));
      s1 += w;
      s2 += w * w;
    }
    return s2 > 0.0 ? s1 * s1 / s2 : 0.0;
  };
  if (target <= 0.0 || ess_at(scale) >= target) return scale;
  double lo = 0.0, hi = scale;
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ess_at(mid) >= target ? lo : hi) = mid;
  }
  return lo;
}

void MonteCarloLocalization::roughen() {
  if (params_.roughen_xy <= 0.0 && params_.roughen_yaw <= 0.0) return;
  std::normal_distribution<double> n(0.0, 1.0);
  for (Particle& p : particles_) {
    p.x += params_.roughen_xy * n(rng_);
    p.y += params_.roughen_xy * n(rng_);
    p.yaw = wrap(p.yaw + params_.roughen_yaw * n(rng_));
  }
}

void MonteCarloLocalization::resample(std::size_t count) {
  // Low-variance (systematic) resampling to `count` particles.
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Particle> next;
  next.reserve(count);
  const double step = 1.0 / static_cast<double>(count);
  const double r = u(rng_) * step;
  double c = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t m = 0; m < count; ++m) {
    const double target = r + static_cast<double>(m) * step;
    while (target > c && i + 1 < particles_.size()) c += particles_[++i].weight;
    next.push_back(particles_[i]);
  }
  for (Particle& p : next) p.weight = step;
  particles_.swap(next);
}

PoseEstimate MonteCarloLocalization::estimate() const {
  PoseEstimate e;
  if (particles_.empty()) return e;
  const CloudStats s = cloud_stats(particles_);
  e.x = s.x;
  e.y = s.y;
  e.yaw = s.yaw;
  e.covariance = s.cov;
  double sq = 0.0;
  const Particle* best = &particles_[0];
  for (const Particle& p : particles_) {
    sq += p.weight * p.weight;
    if (p.weight > best->weight) best = &p;
  }
  e.ess = sq > 0 ? 1.0 / sq : 0.0;
  e.converged = std::sqrt(s.cov(0, 0)) < params_.converged_xy &&
                std::sqrt(s.cov(1, 1)) < params_.converged_xy &&
                std::sqrt(s.cov(2, 2)) < params_.converged_yaw;
  const auto T = pose_on_terrain(map_, s.x, s.y, s.yaw, best->z);
  e.T_world_base = T ? *T
                     : Eigen::Isometry3d(Eigen::Translation3d(s.x, s.y, best->z) *
                                         Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()));
  return e;
}

}  // namespace strata::estimation

namespace strata::estimation::detail {

BeamLogLikelihood::BeamLogLikelihood(double sigma, double eps) {
  constexpr int kEntries = 1024;
  cap_ = static_cast<float>(6.0 * sigma);
  scale_ = static_cast<float>((kEntries - 1) / (6.0 * sigma));
  table_.resize(kEntries);
  for (int i = 0; i < kEntries; ++i) {
    const double d = i / static_cast<double>(scale_);
    table_[static_cast<std::size_t>(i)] =
        static_cast<float>(std::log((1.0 - eps) * std::exp(-d * d / (2.0 * sigma * sigma)) + eps));
  }
}

}  // namespace strata::estimation::detail
