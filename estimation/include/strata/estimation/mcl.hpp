#pragma once
/// @file Monte Carlo localization on an MLS map (DESIGN.md section 7, after Kuemmerle et al. 2007):
/// particles on the terrain, an odometry motion model, a beam-endpoint likelihood against the
/// patches, low-variance resampling, and recovery from kidnapping (augmented MCL).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <strata/mapping/map_layer.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace strata::estimation {

namespace detail {
/// log((1 - eps) exp(-d^2 / (2 sigma^2)) + eps) tabulated over d in [0, 6 sigma] (the update's
/// hot loop evaluates it half a million times).
class BeamLogLikelihood {
 public:
  BeamLogLikelihood() = default;
  BeamLogLikelihood(double sigma, double eps);
  float cap() const { return cap_; }
  double operator()(float d) const {
    const float x = d * scale_;
    const auto i = static_cast<std::size_t>(x);
    if (i + 1 >= table_.size()) return table_.back();
    const float f = x - static_cast<float>(i);
    return table_[i] + f * (table_[i + 1] - table_[i]);
  }

 private:
  std::vector<float> table_;
  float cap_ = 0.0f, scale_ = 0.0f;
};
}  // namespace detail

/// Odometry noise of the motion model (Thrun et al., sample_motion_model_odometry): a move is
/// a rotation, a translation and a rotation, each perturbed in proportion to all three.
struct OdometryNoise {
  double rot_per_rot = 0.05;      ///< alpha1: rotation noise per radian turned [1].
  double rot_per_trans = 0.03;    ///< alpha2: rotation noise per metre driven [rad/m].
  double trans_per_trans = 0.05;  ///< alpha3: translation noise per metre driven [1].
  double trans_per_rot = 0.01;    ///< alpha4: translation noise per radian turned [m/rad].
};

struct MclParams {
  int num_particles = 1000;      ///< Particles while tracking.
  int global_particles = 20000;  ///< Particles of a global (uniform) initialisation.
  OdometryNoise motion;
  int max_beams = 500;      ///< Endpoints used per update, evenly subsampled.
  double sigma_hit = 0.05;  ///< Std-dev of an endpoint's distance to the surface [m].
  /// The same while the cloud is larger than num_particles (global search): a wider likelihood
  /// lets the cloud drift into the right basin instead of settling in a nearby wrong one.
  double sigma_hit_global = 0.15;
  /// While the cloud is global, an update takes only as much of a scan's evidence as leaves
  /// this share of the particles effective (adaptive tempering; the rest of the evidence comes
  /// with the next scans). 20,000 uniform particles lie some decimetres and degrees apart, so
  /// the one that happens to fall next to a pose fitting the scan (in a room alike under a
  /// half turn, as often the wrong one as the right one) otherwise takes the whole cloud at the
  /// first update. 0: off.
  double global_min_ess = 0.1;
  /// Jitter of a global cloud's particles when it is resampled [m, rad] (roughening): the copies
  /// of a basin's best particles spread over the basin and find its best pose, where bare copies
  /// stay where the uniform draw put them (a few decimetres off) for as long as the robot
  /// moves too little to spread them. 0: off.
  double roughen_xy = 0.05, roughen_yaw = 0.03;
  double outlier_probability = 0.1;  ///< Floor of the per-beam likelihood (unmodelled objects).
  /// Beams count as this many independent ones (laser beams are correlated); the log-likelihood
  /// is scaled by independent_beams / beams used.
  double independent_beams = 40.0;
  double horizontal_thickness = 0.05;  ///< A horizontal patch spans this below its top [m].
  double resample_ess_ratio = 0.5;     ///< Resample when ESS / N falls below this.
  double alpha_slow = 0.05;            ///< Long-term average of the likelihood (augmented MCL).
  double alpha_fast = 0.5;             ///< Short-term average; its drop below the long-term one is
                                       ///< how a kidnapping shows.
  double kidnap_ratio = 0.5;           ///< Short / long below this: a kidnapping; the next update
                                       ///< spreads global_particles over the map again.
  /// Short / long between kidnap_ratio and this: the cloud may sit in a wrong basin nearby; the
  /// next update replaces a share (1 - ratio) of the particles by ones around the estimate.
  double local_ratio = 0.9;
  double local_sigma_xy = 0.5, local_sigma_yaw = 0.35;  ///< Spread of those [m, rad].
  /// A cloud tighter than this (std-dev in x and y [m], yaw [rad]) is converged; a larger
  /// (global) cloud is then halved at each update until it holds num_particles.
  double converged_xy = 0.3, converged_yaw = 0.15;
  /// After a map change, the candidate patches (for global initialisation and recovery) of the
  /// cells within this many cells of the touched ones are refreshed; at least traversability's
  /// K + 1, the reach of its propagation [cells].
  int update_margin_cells = 8;
  std::uint64_t seed = 1;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const MclParams& params);

/// A hypothesis: planar pose, the height of the level it stands on, and its weight.
struct Particle {
  double x = 0, y = 0, yaw = 0, z = 0;
  double weight = 0;
};

struct PoseEstimate {
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();  ///< On the terrain.
  double x = 0, y = 0, yaw = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< Of (x, y, yaw) [m^2, rad^2].
  double ess = 0;                                        ///< Effective sample size.
  bool converged = false;
};

/// The filter. Holds a reference to the map (and the traversability layer), which must outlive
/// it; not thread-safe. A derived layer of the map: after each change of the map call update()
/// (the mapping pipeline does) so that global initialisation and recovery draw from the current
/// patches. Particles hold heights, not patch indices, so merges never leave them dangling.
class MonteCarloLocalization final : public mapping::MapLayer {
 public:
  /// `layer` (may be null) restricts global initialisation and recovery to traversable patches
  /// (vertical ones included where the layer passes their top, as on a deck resting on an
  /// abutment); without it, all horizontal patches are candidates.
  /// @throws std::invalid_argument on invalid params or an empty map.
  MonteCarloLocalization(const mapping::MlsMap& map, const mapping::TraversabilityMap* layer,
                         const MclParams& params = {});

  /// Refreshes the candidate patches of the cells near the delta's (all of them when the delta
  /// does not follow this filter's revision). Call after the traversability layer was updated.
  void update(const mapping::MlsMap& map, const mapping::MapDelta& delta) override;
  std::uint64_t revision() const override { return revision_; }
  /// Candidate patches (cell centre x, y and top), in a canonical order; for tests.
  std::vector<Eigen::Vector3f> candidates() const;

  /// Particles around a known pose (std-devs in m and rad).
  void init_gaussian(double x, double y, double yaw, double z, double sigma_xy, double sigma_yaw);
  /// Particles spread uniformly over the candidate patches, with uniform yaw.
  void init_global();

  /// Applies the motion between two odometry poses (T_odom_base, only their planar part).
  void predict(const Eigen::Isometry3d& odom_before, const Eigen::Isometry3d& odom_after);

  /// Weighs the particles by a scan (points in the sensor frame; T_base_sensor the mounting),
  /// then resamples when needed, injecting random particles when the likelihood dropped.
  /// `measured_tilt`, where the robot measures its roll and pitch against gravity (an IMU; the
  /// base's rotation with its heading taken out), stands every particle's sensor with that tilt
  /// instead of the slope of the terrain under it: the 3 x 3 plane under a particle misjudges
  /// the pitch where the ground bends, at a ramp's foot or crest, by up to the ramp's slope,
  /// and the filter then turns the heading to make the pitched laser line fit.
  void update(const std::vector<Eigen::Vector3f>& points_sensor,
              const Eigen::Isometry3d& T_base_sensor,
              const std::optional<Eigen::Matrix3d>& measured_tilt = std::nullopt);

  PoseEstimate estimate() const;
  const std::vector<Particle>& particles() const { return particles_; }
  /// The last update saw a likelihood drop (kidnapping or a bad map) and reinjected particles.
  bool recovering() const { return recovering_; }
  /// Mean per-beam likelihood of the last update (0..1].
  double last_likelihood() const { return last_likelihood_; }

 private:
  double log_likelihood(const Particle& p, const std::vector<Eigen::Vector3f>& beams,
                        const Eigen::Isometry3d& T_base_sensor, double sigma,
                        const std::optional<Eigen::Matrix3d>& tilt) const;
  Particle random_particle();
  void resample(std::size_t count);
  // The share of a scan's scaled log-likelihood (`scale`, at most) a global update applies
  // (MclParams::global_min_ess); `best` = max of `ll`.
  double tempered_scale(const std::vector<double>& ll, double best, double scale) const;
  void roughen();  // MclParams::roughen_xy / roughen_yaw
  void inject_pending();
  void refresh_cell(mapping::CellIndex c);
  const std::vector<Eigen::Vector3f>& flat_candidates();

  const mapping::MlsMap& map_;
  const mapping::TraversabilityMap* layer_;
  MclParams params_;
  std::uint64_t revision_ = 0;
  // Cell centre + top of each candidate patch, by cell; flattened when drawn from.
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3f>> candidates_;
  std::vector<Eigen::Vector3f> flat_;
  bool flat_stale_ = true;
  std::vector<Particle> particles_;
  std::mt19937_64 rng_;
  double w_slow_ = 0, w_fast_ = 0;
  double pending_global_ = 0, pending_local_ = 0;  // shares to replace at the next update
  detail::BeamLogLikelihood tracking_table_, global_table_;
  bool recovering_ = false;
  double last_likelihood_ = 0;
};

}  // namespace strata::estimation
