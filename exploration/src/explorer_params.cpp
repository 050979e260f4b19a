// The loop's parameters: validation, and the defaults fitted to a robot's size and sensor.
#include <algorithm>
#include <cmath>
#include <strata/exploration/explorer.hpp>
#include <string>

namespace strata::exploration {

std::string validate(const LoopParams& p) {
  if (!(p.scan_interval >= 0.0) || !std::isfinite(p.scan_interval))
    return "scan_interval must be finite and >= 0 (0: no scans on the way)";
  if (!(p.localize_interval >= 0.0) || !std::isfinite(p.localize_interval))
    return "localize_interval must be finite and >= 0 (0: odometry alone between scans)";
  if (!(p.explored_scan_interval >= 0.0) || !std::isfinite(p.explored_scan_interval))
    return "explored_scan_interval must be finite and >= 0 (0: no scans on the way)";
  if (p.max_scans < 1) return "max_scans must be >= 1, got " + std::to_string(p.max_scans);
  if (p.max_decisions < 0)
    return "max_decisions must be >= 0, got " + std::to_string(p.max_decisions);
  if (!(p.useless_gain_ratio >= 0.0 && p.useless_gain_ratio <= 1.0))
    return "useless_gain_ratio must be in [0, 1]";
  if (p.max_stalls < 0) return "max_stalls must be >= 0 (0: off)";
  if (!(p.min_progress >= 0.0) || !std::isfinite(p.min_progress))
    return "min_progress must be finite and >= 0";
  if (!(p.blocked_radius >= 0.0) || !std::isfinite(p.blocked_radius))
    return "blocked_radius must be finite and >= 0";
  if (!(p.failed_radius >= 0.0) || !std::isfinite(p.failed_radius))
    return "failed_radius must be finite and >= 0";
  if (p.max_failures_per_decision < 1) return "max_failures_per_decision must be >= 1";
  if (!(p.back_out_distance >= 0.0) || !std::isfinite(p.back_out_distance))
    return "back_out_distance must be finite and >= 0 (0: never back out)";
  if (p.max_back_outs < 0) return "max_back_outs must be >= 0";
  if (!(p.stand_radius >= 0.0) || !std::isfinite(p.stand_radius))
    return "stand_radius must be finite and >= 0";
  return {};
}

namespace {

bool same(const mapping::TraversabilityParams& a, const mapping::TraversabilityParams& b) {
  return a.max_slope == b.max_slope && a.max_roughness == b.max_roughness &&
         a.max_step == b.max_step && a.robot_height == b.robot_height &&
         a.robot_radius == b.robot_radius && a.kernel_sigma == b.kernel_sigma &&
         a.iterations == b.iterations;
}

bool same(const planning::CostParams& a, const planning::CostParams& b) {
  return a.penalty_weight == b.penalty_weight && a.max_step == b.max_step;
}

}  // namespace

std::string validate(const ExplorerParams& p) {
  // The loop keeps one traversability layer (the pipeline's, which the planner reads) and one
  // patch graph (the planner's, which the travel costs' Dijkstra reads): a second copy set to
  // other values would be ignored without a word.
  if (!same(p.planner.traversability, p.pipeline.traversability))
    return "planner.traversability differs from pipeline.traversability, but the loop keeps one "
           "layer (the pipeline's); set both alike";
  if (!same(p.exploration.travel.cost, p.planner.cost))
    return "exploration.travel.cost differs from planner.cost, but the loop's Dijkstra uses the "
           "planner's graph; set both alike";
  std::string problem = validate(p.exploration);
  if (!problem.empty()) return "exploration." + problem;
  problem = validate(p.loop);
  if (!problem.empty()) return "loop." + problem;
  problem = planning::validate(p.planner);
  if (!problem.empty()) return "planner." + problem;
  problem = estimation::validate(p.pipeline);
  if (!problem.empty()) return "pipeline." + problem;
  return {};
}

planning::Footprint footprint_of(const robot::RobotModel& model, const planning::Footprint& base) {
  planning::Footprint f = base;
  const robot::BodyBox& b = model.body();
  f.length = 2.0 * std::max(std::abs(b.min.x()), std::abs(b.max.x()));
  f.width = 2.0 * std::max(std::abs(b.min.y()), std::abs(b.max.y()));
  f.robot_height = model.height();
  return f;
}

planning::PlannerParams loop_planner_defaults() {
  planning::PlannerParams p;
  // A budget of checks rather than of time, so that a seeded run repeats on any machine under
  // any load (each query at most 2 s all the same).
  p.max_checks = 10000;
  p.time_limit = 2.0;
  // A wall's surface lies anywhere in the cell that holds it and the pose is some centimetres
  // off: paths keep this much more room where they can (Explorer falls back to none).
  p.footprint.clearance = 0.03;
  p.simplify_margin = 0.05;
  return p;
}

ExplorerParams params_for(const robot::RobotModel& model, const ExplorerParams& base) {
  ExplorerParams p = base;
  p.planner.footprint = footprint_of(model, p.planner.footprint);
  for (mapping::TraversabilityParams* t : {&p.planner.traversability, &p.pipeline.traversability}) {
    t->robot_radius = 0.5 * p.planner.footprint.width;
    t->robot_height = p.planner.footprint.robot_height;
  }
  p.pipeline.base_height = -model.ground_z();
  widen_mcl_margin(p.pipeline);
  return p;
}

void widen_mcl_margin(estimation::MappingPipelineParams& pipeline) {
  pipeline.mcl.update_margin_cells =
      std::max(pipeline.mcl.update_margin_cells,
               mapping::change_reach(pipeline.traversability, pipeline.map.resolution));
}

ExplorerParams params_for(const robot::RobotModel& model) {
  const ExplorerParams defaults;
  return params_for(model, defaults);
}

ExplorerParams explore_defaults(const robot::RobotModel& model) {
  ExplorerParams base;
  // On indoor.sdf one accepted loop closure tilted the map and took 17 % of the coverage with
  // it; odometry plus registration against the map keep the APE near 6 cm there without them.
  base.pipeline.loops.enabled = false;
  base.pipeline.tilt_from_odometry = true;
  ExplorerParams p = params_for(model, base);
  p.pipeline.insert.max_range = model.laser().max_range;
  return p;
}

}  // namespace strata::exploration
