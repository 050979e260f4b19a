#include "explore/explore_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <strata/data/scan_log.hpp>
#include <strata/estimation/trajectory_error.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>

#include "config/tie.hpp"
#include "config/visit_mapping.hpp"
#include "config/visit_planning.hpp"
#include "explore/explore_outputs.hpp"
#include "run/interrupt.hpp"
#include "run/output_folder.hpp"

namespace strata::apps {
namespace {

using Clock = std::chrono::steady_clock;

std::string source_file(const char* relative) {
  return (std::filesystem::path(STRATA_SOURCE_DIR) / relative).string();
}

void require_file(const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw std::invalid_argument(std::string(what) + " '" + path + "' does not exist");
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::invalid_argument(std::string(what) + " '" + path + "' is not a file");
  }
}

}  // namespace

void resolve_defaults(ExploreOptions& o) {
  if (o.world.empty()) o.world = source_file("data/worlds/indoor.sdf");
  if (o.robot.empty()) o.robot = source_file("data/robots/pioneer2at.urdf");
  require_file(o.world, "--world");
  require_file(o.robot, "--robot");
}

config::StackConfig explore_config(const ExploreOptions& o, const robot::RobotModel& model) {
  config::StackConfig c;
  // The robot's own size and sensor; a --config file may still override them.
  const exploration::ExplorerParams fitted = exploration::explore_defaults(model);
  c.planner = fitted.planner;
  c.pipeline = fitted.pipeline;
  c.sim.robot.seed = o.seed;
  c.sim.robot.lidar.seed = o.seed;
  c.exploration.candidates.seed = o.seed;
  c.planner.seed = static_cast<std::uint32_t>(o.seed);
  if (!o.config.empty()) {
    config::KeySet given;
    config::load_config(o.config, c, &given);
    tie_explore_config(given, c, o.config);
  }
  if (o.strategy) {
    const auto s = exploration::parse_strategy(*o.strategy);
    if (!s)
      throw std::invalid_argument("--strategy must be paper, nearest-frontier or max-gain, got '" +
                                  *o.strategy + "'");
    c.exploration.utility.strategy = *s;
  }
  if (o.alpha) c.exploration.utility.alpha = *o.alpha;
  if (o.max_scans) c.loop.max_scans = *o.max_scans;
  if (o.no_noise) {
    c.sim.robot.odometry = {0.0, 0.0, 0.0};
    c.sim.robot.lidar.noise = false;
  }
  return c;
}

void tie_explore_config(const config::KeySet& given, config::StackConfig& c,
                        const std::string& source) {
  config::tie(c.planner.traversability, c.pipeline.traversability, "planner.traversability",
              "pipeline.traversability", given, source);
  config::tie(c.planner.cost, c.exploration.travel.cost, "planner.cost", "exploration.travel.cost",
              given, source);
  // The robot's size is one quantity in both: a footprint the source gave resizes the
  // traversability it did not.
  const auto gave_none = [&](const char* field) {
    return !given.count(std::string("planner.traversability.") + field) &&
           !given.count(std::string("pipeline.traversability.") + field);
  };
  const planning::Footprint& f = c.planner.footprint;
  for (mapping::TraversabilityParams* t : {&c.planner.traversability, &c.pipeline.traversability}) {
    if (given.count("planner.footprint.width") && gave_none("robot_radius")) {
      t->robot_radius = 0.5 * f.width;
    }
    if (given.count("planner.footprint.robot_height") && gave_none("robot_height")) {
      t->robot_height = f.robot_height;
    }
  }
  exploration::widen_mcl_margin(c.pipeline);
}

const std::vector<std::string>& explore_outputs() {
  static const std::vector<std::string> names{"map.mls",
                                              "map.ply",
                                              "map_height.png",
                                              "map_traversability.png",
                                              "map_exploration.png",
                                              "trajectory.tum",
                                              "ground_truth.tum",
                                              "metrics.csv",
                                              "decisions.csv",
                                              "paths.json",
                                              "graph.g2o",
                                              "report.html",
                                              "summary.json"};
  return names;
}

ExploreRun run_explore(const ExploreOptions& options) {
  const auto t_start = Clock::now();
  ExploreRun run;
  run.options = options;
  resolve_defaults(run.options);
  const ExploreOptions& o = run.options;
  const robot::RobotModel model = robot::load_robot_model(o.robot);
  run.config = explore_config(o, model);
  exploration::ExplorerParams params;
  params.exploration = run.config.exploration;
  params.loop = run.config.loop;
  params.planner = run.config.planner;
  params.pipeline = run.config.pipeline;
  const std::string problem = exploration::validate(params);
  if (!problem.empty()) throw std::invalid_argument("configuration: " + problem);
  if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.yaw)) {
    throw std::invalid_argument("--start must be finite");
  }

  const sim::RayCaster world(sim::load_world(o.world));
  sim::SimRobotParams robot_params = run.config.sim.robot;
  sim::SimulatedRobot robot(world, model, o.x, o.y, o.yaw, robot_params);
  // The map frame is where odometry started.
  const Eigen::Isometry3d T_map_world = robot.T_world_odom_for_evaluation().inverse();

  // The reference of coverage: the world's ground truth, reachable from the start.
  sim::GroundTruthParams gt = run.config.sim.ground_truth;
  gt.map = run.config.pipeline.map;
  exploration::CoverageParams cp;
  cp.traversability = run.config.planner.traversability;
  cp.cost = run.config.planner.cost;
  const Eigen::Vector3d start_ground =
      robot.true_pose_for_evaluation() * Eigen::Vector3d(0, 0, model.ground_z());
  const exploration::CoverageReference reference(sim::ground_truth_map(world, gt), start_ground,
                                                 cp);
  run.reference_patches = reference.size();

  // With the optional log/ folder: an earlier run's log is replaced too, never left beside.
  std::vector<std::string> outputs = explore_outputs();
  outputs.push_back("log");
  prepare_output_folder(o.out, outputs, o.force);

  // The scans as the pipeline got them, for `strata build-map` to rebuild the run offline.
  data::ScanLog log;
  log.sensor.robot = model.name();
  log.sensor.range_sigma = model.laser().noise_stddev;
  log.sensor.min_range = model.laser().min_range;
  log.sensor.max_range = model.laser().max_range;
  log.sensor.base_height = -model.ground_z();

  exploration::Explorer explorer(robot, params);
  explorer.on_scan = [&](const exploration::ScanEvent& e) {
    if (o.write_log) {
      data::add_scan(log, e.input->points_sensor, e.input->stamp, e.input->T_odom_base,
                     e.input->T_base_sensor, robot.true_pose_for_evaluation());
    }
    ScanRow row;
    row.scan = e.scan;
    row.time = e.time;
    row.distance = e.distance;
    row.viewpoints = e.viewpoints;
    row.at_viewpoint = e.at_viewpoint;
    row.patches = explorer.pipeline().map().patch_count();
    row.coverage = reference.coverage(explorer.pipeline().map(), explorer.layer(), T_map_world);
    row.verdict = estimation::to_string(e.report->verdict);
    row.rebuilt = e.report->rebuilt;
    row.loop_closures = e.report->loop_closures;
    row.stamp = e.time;
    row.T_map_base = e.report->T_map_base;
    row.T_map_base_true = T_map_world * robot.true_pose_for_evaluation();
    run.scans.push_back(row);
    // Even with --quiet: it says the run's setup is likely wrong.
    if (!e.report->warning.empty()) {
      std::fprintf(stderr, "strata: warning: scan %d: %s\n", e.scan, e.report->warning.c_str());
    }
  };
  if (o.write_log) {
    explorer.on_localize = [&](const exploration::LocalizeEvent& e) {
      data::add_line(log, e.input->points_sensor, e.input->stamp, e.input->T_odom_base);
    };
  }
  explorer.on_decision = [&](const exploration::DecisionEvent& e) {
    DecisionRow row;
    row.decision = e.decision;
    row.scan = e.scan;
    const exploration::Decision& d = *e.decision_data;
    row.candidates = static_cast<int>(d.candidates.candidates.size());
    row.evaluated = static_cast<int>(d.evaluated.size());
    row.clusters = static_cast<int>(d.frontiers.clusters.size());
    row.chosen = d.chosen.has_value();
    row.seconds = e.seconds;
    row.frontier_s = d.seconds.frontiers;
    row.travel_s = d.seconds.travel;
    row.candidates_s = d.seconds.candidates;
    row.confirm_s = d.seconds.confirm;
    row.gain_s = d.seconds.gain;
    row.plan_s = std::max(0.0, e.seconds - d.seconds.total);
    if (d.chosen) {
      const exploration::Evaluation& ev = d.evaluated[*d.chosen];
      row.viewpoint = e.viewpoint;
      row.gain = ev.gain;
      row.cost = ev.cost;
      row.utility = ev.utility;
      row.plan_status = planning::to_string(e.plan.status);
      row.plan_message = e.plan.message;
      row.path = e.plan.waypoints;
    }
    run.decisions.push_back(row);
    if (o.quiet) return;
    const ScanRow* last = run.scans.empty() ? nullptr : &run.scans.back();
    char viewpoint[64] = "none";
    if (row.chosen)
      std::snprintf(viewpoint, sizeof viewpoint, "(%.2f, %.2f)", row.viewpoint.x(),
                    row.viewpoint.y());
    std::printf(
        "decision %3d: %4d candidates, viewpoint %s, scans %d, distance %.1f m, coverage %.3f, "
        "patches %zu, %.2f s\n",
        row.decision, row.candidates, viewpoint, last ? last->scan + 1 : 0,
        last ? last->distance : 0.0, last ? last->coverage : 0.0,
        last ? last->patches : std::size_t{0}, row.seconds);
    std::fflush(stdout);
  };
  const InterruptRequest interrupt;
  explorer.stop_requested = [] { return InterruptRequest::requested(); };
  run.result = explorer.run();
  if (InterruptRequest::requested()) run.result.terminated_reason = "interrupted";

  run.coverage = reference.coverage(explorer.pipeline().map(), explorer.layer(), T_map_world);
  run.map_error = reference.map_error(explorer.pipeline().map(), T_map_world);
  // Localization: the final estimate of every scan against the truth in the map frame (one pose
  // per scan in both), as evo's APE without alignment.
  const std::vector<Eigen::Isometry3d> estimate = explorer.pipeline().trajectory();
  std::vector<Eigen::Isometry3d> truth;
  for (std::size_t k = 0; k < run.scans.size(); ++k) {
    run.scans[k].T_map_base = estimate[k];
    truth.push_back(run.scans[k].T_map_base_true);
  }
  run.localization_ape = estimation::trajectory_error(estimate, truth).ape.rmse;
  run.wall_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  write_explore_outputs(run, explorer);
  if (o.write_log) {
    data::write_scan_log((std::filesystem::path(o.out) / "log").string(), log);
    run.written.push_back("log");
  }
  return run;
}

}  // namespace strata::apps
