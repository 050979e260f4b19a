#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/register_scan_to_map.hpp>
#include <strata/estimation/register_scans.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_range.hpp>

#include "acceptance.hpp"
#include "graph_edges.hpp"
#include "loop_closure.hpp"
#include "metascan.hpp"
#include "odometry_tilt.hpp"
#include "scan_store.hpp"

namespace strata::estimation {
namespace {

using Clock = std::chrono::steady_clock;

// MCL's guess counts as the odometry's when it is this close [m, rad]: registering from both
// would find the same minimum.
constexpr double kSameGuessTranslation = 0.02;
constexpr double kSameGuessRotation = 0.005;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

using detail::difference;

// The roll and pitch MCL stands its particles with: the odometry's where it measures them.
std::optional<Eigen::Matrix3d> measured_tilt(bool tilt_from_odometry, const ScanInput& scan) {
  if (!tilt_from_odometry) return std::nullopt;
  return detail::tilt_of(scan.T_odom_base);
}

}  // namespace

struct MappingPipeline::Impl {
  struct ScanMeta {
    Eigen::Isometry3d T_odom_base, T_base_sensor;
    double stamp = 0;
    std::string name;
  };
  detail::ScanStore store;
  std::vector<ScanMeta> scans;
  std::vector<Eigen::Isometry3d> inserted_at;  // poses the current map was built with
  detail::LoopTries tries;
  detail::Metascan metascan;  // RegistrationTarget::scans: the latest scans' points
  std::size_t loops_since_optimization = 0;
  double driven_since_registration = 0.0;  // [m] by odometry
  // The latest localization taken since the last scan (localize()), and the odometry of MCL's
  // latest prediction (the last scan's or the last localization's).
  std::optional<Eigen::Isometry3d> T_map_odom_fix;
  Eigen::Isometry3d fix_odom = Eigen::Isometry3d::Identity();  // the odometry at that fix
  Eigen::Isometry3d mcl_odom = Eigen::Isometry3d::Identity();
  detail::OdometryTiltCheck tilt_check;

  Impl(const std::string& dir, int metascan_scans) : store(dir), metascan(metascan_scans) {}
};

MappingPipeline::MappingPipeline(const MappingPipelineParams& params)
    : params_(params), map_(params.map), walls_(params.registration.refine.wall_search_cells) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("MappingPipeline: " + problem);
  traversability_ = mapping::compute_traversability(map_, params_.traversability);
  impl_ = std::make_unique<Impl>(params.scratch_dir, params.metascan.scans);
}

MappingPipeline::~MappingPipeline() = default;

const std::string& MappingPipeline::scratch_dir() const { return impl_->store.dir(); }

std::vector<Eigen::Isometry3d> MappingPipeline::trajectory() const {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(graph_.nodes.size());
  for (const PoseGraphNode& n : graph_.nodes) out.push_back(n.T_world_node);
  return out;
}

Eigen::Isometry3d MappingPipeline::T_map_odom() const {
  if (graph_.nodes.empty()) return Eigen::Isometry3d::Identity();
  if (impl_->T_map_odom_fix) return *impl_->T_map_odom_fix;
  return graph_.nodes.back().T_world_node * impl_->scans.back().T_odom_base.inverse();
}

void MappingPipeline::attach(mapping::MapLayer& layer) {
  if (std::find(attached_.begin(), attached_.end(), &layer) != attached_.end()) return;
  catch_up();  // attached layers may read the pipeline's own ones when they update
  attached_.push_back(&layer);
  // A layer built from the map as it is now is current already.
  if (layer.revision() != map_.revision())
    layer.update(map_, mapping::full_delta(layer.revision(), map_.revision()));
}

void MappingPipeline::detach(mapping::MapLayer& layer) {
  attached_.erase(std::remove(attached_.begin(), attached_.end(), &layer), attached_.end());
}

bool MappingPipeline::lazy_layers() const {
  return attached_.empty() && params_.mcl.kidnap_ratio <= 0.0 && params_.mcl.local_ratio <= 0.0;
}

void MappingPipeline::catch_up() const {
  if (pending_.empty()) return;
  // Composing many deltas costs more than recomputing: their union soon covers the map.
  const mapping::MapDelta delta =
      pending_.size() == 1 ? pending_.front()
                           : mapping::full_delta(traversability_.revision, map_.revision());
  pending_.clear();
  mapping::update_traversability(traversability_, map_, delta, params_.traversability);
  if (mcl_) mcl_->update(map_, delta);
}

const mapping::TraversabilityMap& MappingPipeline::traversability() const {
  catch_up();
  return traversability_;
}

const MonteCarloLocalization* MappingPipeline::mcl() const {
  catch_up();
  return mcl_.get();
}

void MappingPipeline::update_layers(const mapping::MapDelta& delta) {
  walls_.update(map_, delta);
  pending_.push_back(delta);
  if (!lazy_layers()) catch_up();
  for (mapping::MapLayer* layer : attached_) layer->update(map_, delta);
}

ScanReport MappingPipeline::add_scan(const ScanInput& scan) {
  if (!scan.T_odom_base.matrix().allFinite() || !scan.T_base_sensor.matrix().allFinite()) {
    throw std::invalid_argument("MappingPipeline::add_scan: scan '" + scan.name +
                                "' has a non-finite pose");
  }
  // A pose the map cannot hold is rejected before any state changes (insertion would reject its
  // points only after registration, MCL and the scan store had taken the scan).
  const Eigen::Vector3d at = scan.T_odom_base * scan.T_base_sensor.translation();
  const double limit = std::min(params_.insert.max_abs_coordinate, mapping::max_coordinate(map_));
  if (!(at.cwiseAbs().maxCoeff() <= limit)) {
    throw std::invalid_argument("MappingPipeline::add_scan: scan '" + scan.name +
                                "' has its sensor at " + mapping::position_text(at) + ", beyond " +
                                std::to_string(limit) +
                                " m of the origin (insert.max_abs_coordinate or the map's range)");
  }
  Impl& m = *impl_;
  const auto t_start = Clock::now();
  ScanReport r;
  r.index = m.scans.size();
  r.name = scan.name;
  r.delta = mapping::MapDelta{};
  r.delta.base_revision = r.delta.revision = map_.revision();

  auto t = Clock::now();
  const bool to_scans =
      params_.register_scans && params_.registration_target == RegistrationTarget::scans;
  // The map's registration and MCL use the preprocessed scan; registration against scans its own.
  FilteredCloud pre;
  if (!to_scans || params_.use_mcl) pre = preprocess(scan.points_sensor, params_.preprocess);
  std::vector<Eigen::Vector3f> meta;
  if (to_scans)
    meta =
        detail::metascan_cloud(scan.points_sensor, params_.preprocess, params_.metascan.voxel_size);
  m.store.put(r.index, scan.points_sensor);
  r.seconds.preprocess = since(t);

  const Eigen::Isometry3d& T_bs = scan.T_base_sensor;
  // The base standing on the ground, for MCL: particles sit on patch tops.
  const Eigen::Isometry3d T_ground_sensor = Eigen::Translation3d(0, 0, params_.base_height) * T_bs;
  Eigen::Isometry3d T = scan.T_odom_base;  // the first scan defines the map frame
  if (r.index > 0) {
    const Impl::ScanMeta& prev = m.scans.back();
    const Eigen::Isometry3d T_pred = T_map_odom() * scan.T_odom_base;
    Eigen::Isometry3d init = T_pred;
    bool mcl_moved = false;  // MCL's guess differs from the odometry's
    t = Clock::now();
    if (mcl_) {
      mcl_->predict(m.mcl_odom, scan.T_odom_base);
      const std::vector<Eigen::Vector3f> beams = in_mapped_cells(pre.points, T_pred * T_bs);
      if (!beams.empty())
        mcl_->update(beams, T_ground_sensor, measured_tilt(params_.tilt_from_odometry, scan));
      const PoseEstimate e = mcl_->estimate();
      const Eigen::Isometry3d T_mcl = detail::planar_update(e, T_pred);
      const auto [dt, dr] = difference(T_pred, T_mcl);
      if (detail::mcl_plausible(e, dt, dr, params_.acceptance, m.driven_since_registration)) {
        init = T_mcl;
        mcl_moved = dt > kSameGuessTranslation || dr > kSameGuessRotation;
      }
    }
    r.seconds.mcl = since(t);
    T = init;
    r.verdict = ScanVerdict::unregistered;
    if (params_.register_scans) {
      t = Clock::now();
      const auto register_from = [&](const Eigen::Isometry3d& guess) {
        return to_scans ? register_scans(meta, m.metascan.target([&](std::size_t k) {
          return graph_.nodes[k].T_world_node * m.scans[k].T_base_sensor;
        }),
                                         guess * T_bs, params_.registration)
                        : register_scan_to_map(pre.points, map_, walls_, guess * T_bs,
                                               params_.registration);
      };
      RegistrationResult reg = register_from(init);
      Eigen::Isometry3d guess = init;
      // MCL can converge along a corridor to a place its walls cannot tell apart, and the
      // registration then settles there too (the indoor world showed 0.2 m off in a door).
      // From the odometry's guess as well, the one that fits the map better wins.
      if (mcl_moved) {
        RegistrationResult from_odometry = register_from(T_pred);
        if (from_odometry.ok() && (!reg.ok() || from_odometry.fitness < reg.fitness)) {
          reg = std::move(from_odometry);
          guess = T_pred;
        }
      }
      const double driven =
          m.driven_since_registration + difference(prev.T_odom_base, scan.T_odom_base).first;
      std::optional<double> since_fix;
      if (m.T_map_odom_fix) since_fix = difference(m.fix_odom, scan.T_odom_base).first;
      bool turned = false;
      r.reason = detail::judge_or_retry(reg, guess, register_from, T_pred, T_bs, driven, since_fix,
                                        params_.acceptance, turned);
      counts_.turned_registrations += turned;
      r.seconds.registration = since(t);
      r.inlier_ratio = reg.inlier_ratio;
      r.fitness = reg.fitness;
      const Eigen::Isometry3d T_reg = reg.T_target_source * T_bs.inverse();
      if (r.reason.empty()) {
        T = T_reg;
        r.verdict = ScanVerdict::registered;
        r.covariance = reg.covariance;
        ++counts_.registered;
        if (reg.held_directions > 0) ++counts_.held_registrations;
        m.driven_since_registration = 0.0;
        if (mcl_) {
          mcl_->init_gaussian(T.translation().x(), T.translation().y(), yaw_of(T),
                              T.translation().z() - params_.base_height, 0.03, 0.5 * M_PI / 180.0);
        }
      } else {
        r.verdict = ScanVerdict::rejected;
        ++counts_.registration_failures;
        m.driven_since_registration = driven;
      }
      if (r.verdict == ScanVerdict::registered) {
        const Eigen::Isometry3d T_prev = graph_.nodes.back().T_world_node;
        graph_.edges.push_back(detail::measured_edge(
            r.index - 1, r.index, EdgeKind::registration, T_prev.inverse() * T,
            detail::right_covariance_of_product(reg.covariance, T_prev.inverse(),
                                                T_prev.inverse() * T),
            params_.registration_sigma_translation, params_.registration_sigma_rotation));
      }
    }
  }

  if (params_.tilt_from_odometry) {
    if (r.verdict == ScanVerdict::registered) m.tilt_check.check(T, scan.T_odom_base, r, counts_);
    T = detail::with_tilt_of(T, scan.T_odom_base);
  }
  t = Clock::now();
  data::Scan s;
  s.points = scan.points_sensor;
  s.T_world_sensor = T * T_bs;
  s.stamp = scan.stamp;
  const mapping::InsertStats st = mapping::insert_scan(map_, s, params_.insert);
  r.points = st.inserted;
  r.seconds.insertion = since(t);
  t = Clock::now();
  update_layers(st.delta);
  if (params_.use_mcl && !mcl_ && map_.patch_count() > 0) {
    catch_up();  // the filter takes its candidates from the traversability layer
    try {
      mcl_ = std::make_unique<MonteCarloLocalization>(map_, &traversability_, params_.mcl);
      mcl_->init_gaussian(T.translation().x(), T.translation().y(), yaw_of(T),
                          T.translation().z() - params_.base_height, 0.03, 0.5 * M_PI / 180.0);
    } catch (const std::invalid_argument&) {
      mcl_.reset();  // nothing to stand on yet: try again after the next scan
    }
  }
  r.seconds.layers = since(t);
  r.delta = st.delta;
  r.T_map_base = T;

  t = Clock::now();
  graph_.nodes.push_back({static_cast<int>(r.index), T});
  if (r.index > 0) {
    graph_.edges.push_back(detail::odometry_edge(r.index - 1, r.index, m.scans.back().T_odom_base,
                                                 scan.T_odom_base, params_.odometry_noise));
  }
  m.scans.push_back({scan.T_odom_base, T_bs, scan.stamp, scan.name});
  m.T_map_odom_fix.reset();
  m.mcl_odom = scan.T_odom_base;
  m.inserted_at.push_back(T);
  if (to_scans) m.metascan.add(r.index, std::move(meta));
  r.seconds.graph = since(t);

  if (params_.loops.enabled && params_.register_scans) {
    t = Clock::now();
    const detail::LoopContext ctx{m.store, graph_,
                                  [&](std::size_t k) { return m.scans[k].T_base_sensor; }};
    const std::vector<PoseGraphEdge> loops =
        detail::close_loops(ctx, r.index, params_.loops, params_.registration, params_.preprocess,
                            params_.registration_sigma_translation,
                            params_.registration_sigma_rotation, m.tries, counts_.loop_candidates);
    for (const PoseGraphEdge& e : loops) graph_.edges.push_back(e);
    r.loop_closures = static_cast<int>(loops.size());
    counts_.loop_closures += loops.size();
    m.loops_since_optimization += loops.size();
    r.seconds.loop_closure = since(t);
  }
  if (r.loop_closures > 0) {
    const ScanReport o = settle(false);
    r.optimized = o.optimized;
    r.rebuilt = o.rebuilt;
    r.seconds.optimization = o.seconds.optimization;
    r.seconds.rebuild = o.seconds.rebuild;
    if (o.rebuilt) r.delta = mapping::compose(r.delta, o.delta);
    r.T_map_base = graph_.nodes.back().T_world_node;
  }

  r.seconds.total = since(t_start);
  ++counts_.scans;
  counts_.points += r.points;
  StageSeconds add = r.seconds;
  add.optimization = add.refinement = add.rebuild = 0;  // settle() counted them
  counts_.seconds += add;
  return r;
}

std::vector<Eigen::Vector3f> MappingPipeline::in_mapped_cells(
    const std::vector<Eigen::Vector3f>& points_sensor,
    const Eigen::Isometry3d& T_map_sensor) const {
  // Only beams ending in mapped cells: the rest say nothing about the pose yet.
  std::vector<Eigen::Vector3f> beams;
  const Eigen::Isometry3f T = T_map_sensor.cast<float>();
  for (const Eigen::Vector3f& p : points_sensor) {
    const Eigen::Vector3f q = T * p;
    if (mapping::in_range(map_, q.x(), q.y()) && !map_.patches(map_.cell_at(q.x(), q.y())).empty())
      beams.push_back(p);
  }
  return beams;
}

LocalizeReport MappingPipeline::localize(const ScanInput& scan) {
  if (!scan.T_odom_base.matrix().allFinite() || !scan.T_base_sensor.matrix().allFinite()) {
    throw std::invalid_argument("MappingPipeline::localize: scan '" + scan.name +
                                "' has a non-finite pose");
  }
  const auto t0 = Clock::now();
  LocalizeReport r;
  r.T_map_base = T_map_odom() * scan.T_odom_base;
  if (graph_.nodes.empty()) {
    r.reason = "no scan was inserted yet";
    return r;
  }
  if (!mcl_) {
    r.reason = params_.use_mcl ? "MCL has no ground to stand on yet" : "MCL is off (use_mcl)";
    return r;
  }
  Impl& m = *impl_;
  catch_up();
  ++counts_.localizations;
  const Eigen::Isometry3d& T_bs = scan.T_base_sensor;
  const Eigen::Isometry3d T_ground_sensor = Eigen::Translation3d(0, 0, params_.base_height) * T_bs;
  const Eigen::Isometry3d T_prior = r.T_map_base;
  mcl_->predict(m.mcl_odom, scan.T_odom_base);
  m.mcl_odom = scan.T_odom_base;
  const FilteredCloud pre = preprocess(scan.points_sensor, params_.preprocess);
  const std::vector<Eigen::Vector3f> beams = in_mapped_cells(pre.points, T_prior * T_bs);
  r.beams = beams.size();
  const auto min_beams = static_cast<std::size_t>(params_.acceptance.min_localization_beams);
  if (beams.empty()) {
    r.reason = "no beam ends in a mapped cell";
  } else if (beams.size() < min_beams) {
    r.reason = "only " + std::to_string(beams.size()) +
               " beams end in mapped cells, fewer than acceptance.min_localization_beams (" +
               std::to_string(min_beams) + ")";
  } else {
    mcl_->update(beams, T_ground_sensor, measured_tilt(params_.tilt_from_odometry, scan));
    const PoseEstimate e = mcl_->estimate();
    r.covariance = e.covariance;
    const Eigen::Isometry3d T_mcl = detail::planar_update(e, T_prior);
    // Gated against odometry alone since the last scan, as add_scan gates MCL's guess: a chain
    // of localizations cannot walk the estimate farther off than that.
    const Impl::ScanMeta& last = m.scans.back();
    const Eigen::Isometry3d T_odometry =
        graph_.nodes.back().T_world_node * last.T_odom_base.inverse() * scan.T_odom_base;
    const double driven =
        m.driven_since_registration + difference(last.T_odom_base, scan.T_odom_base).first;
    const auto [dt, dr] = difference(T_odometry, T_mcl);
    if (!e.converged) {
      r.reason = "MCL has not converged";
    } else if (!detail::mcl_plausible(e, dt, dr, params_.acceptance, driven)) {
      r.reason =
          "MCL's estimate is " + std::to_string(dt) + " m from odometry's, more than it can be off";
    } else {
      m.T_map_odom_fix = T_mcl * scan.T_odom_base.inverse();
      m.fix_odom = scan.T_odom_base;
      r.applied = true;
      r.T_map_base = T_mcl;
      ++counts_.localizations_applied;
    }
  }
  r.seconds = since(t0);
  counts_.seconds.mcl += r.seconds;
  counts_.seconds.total += r.seconds;
  return r;
}

ScanReport MappingPipeline::finish() {
  ScanReport r = settle(true);
  const auto t = Clock::now();
  catch_up();
  r.seconds.layers = since(t);
  counts_.seconds.layers += r.seconds.layers;
  counts_.seconds.total += r.seconds.layers;
  return r;
}

ScanReport MappingPipeline::settle(bool final_pass) {
  Impl& m = *impl_;
  ScanReport r;
  r.index = m.scans.size();
  r.verdict = ScanVerdict::unregistered;
  r.delta.base_revision = r.delta.revision = map_.revision();
  if (graph_.nodes.size() < 2) return r;
  auto t = Clock::now();
  if (m.loops_since_optimization > 0) {
    const PoseGraphSolveResult solved = optimize_pose_graph(graph_, params_.graph);
    r.seconds.optimization = since(t);
    counts_.seconds.optimization += r.seconds.optimization;
    if (solved.status == SolveStatus::failed) {
      r.reason = "pose-graph optimisation failed: " + solved.message;
      return r;
    }
    graph_ = solved.graph;
    r.optimized = true;
    ++counts_.optimizations;
    m.loops_since_optimization = 0;
  }
  if (final_pass && params_.register_scans && params_.metascan.refinement_rounds > 0) {
    t = Clock::now();
    std::vector<Eigen::Isometry3d> poses = trajectory();
    const detail::RefinementStats st = detail::refine_jointly(
        m.store, poses, [&](std::size_t k) { return m.scans[k].T_base_sensor; }, params_.preprocess,
        params_.metascan, params_.registration, params_.acceptance);
    for (std::size_t k = 0; k < poses.size(); ++k) graph_.nodes[k].T_world_node = poses[k];
    counts_.refinement_rounds += static_cast<std::size_t>(st.rounds);
    counts_.refinement_rejected += st.rejected;
    r.seconds.refinement = since(t);
    counts_.seconds.refinement += r.seconds.refinement;
  }
  double moved_t = 0, moved_r = 0;
  for (std::size_t k = 0; k < graph_.nodes.size(); ++k) {
    const auto [dt, dr] = difference(m.inserted_at[k], graph_.nodes[k].T_world_node);
    moved_t = std::max(moved_t, dt);
    moved_r = std::max(moved_r, dr);
  }
  if (moved_t <= params_.rebuild_translation && moved_r <= params_.rebuild_rotation) return r;

  t = Clock::now();
  mapping::MlsMap rebuilt(params_.map);
  mapping::InsertParams ip = params_.insert;
  ip.record_delta = false;
  for (std::size_t k = 0; k < graph_.nodes.size(); ++k) {
    data::Scan s;
    s.points = m.store.get(k);
    s.T_world_sensor = graph_.nodes[k].T_world_node * m.scans[k].T_base_sensor;
    s.stamp = m.scans[k].stamp;
    mapping::insert_scan(rebuilt, s, ip);
    m.inserted_at[k] = graph_.nodes[k].T_world_node;
  }
  r.delta = mapping::replace_map(map_, std::move(rebuilt));
  update_layers(r.delta);
  if (mcl_) {
    const Eigen::Isometry3d& T = graph_.nodes.back().T_world_node;
    mcl_->init_gaussian(T.translation().x(), T.translation().y(), yaw_of(T),
                        T.translation().z() - params_.base_height, 0.03, 0.5 * M_PI / 180.0);
  }
  m.T_map_odom_fix.reset();  // the filter starts again at the last scan's moved pose
  m.mcl_odom = m.scans.back().T_odom_base;
  r.rebuilt = true;
  ++counts_.rebuilds;
  r.seconds.rebuild = since(t);
  counts_.seconds.rebuild += r.seconds.rebuild;
  return r;
}

}  // namespace strata::estimation
