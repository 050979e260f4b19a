// strata explore: the main job. A simulated robot explores a world by itself (DESIGN.md section
// 5) until no candidate viewpoint is left; the work is in explore/, the configuration in config/.

#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <strata/robot/robot_model.hpp>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "config/stack_config.hpp"
#include "explore/explore_run.hpp"
#include "parse_position.hpp"

namespace strata::apps {
namespace {

struct ExploreFlags {
  ExploreOptions options;
  std::string start = "0,0,0";
  std::string strategy;
  double alpha = 0.0;
  int max_scans = 0;
  bool print_config = false;
};

void run(ExploreFlags& f, bool strategy_given, bool alpha_given, bool max_scans_given) {
  ExploreOptions& o = f.options;
  const std::vector<double> s = parse_numbers(f.start, "--start");
  if (s.size() != 3)
    throw CLI::ParseError("--start expects x,y,yaw (metres, radians), got '" + f.start + "'",
                          CLI::ExitCodes::ValidationError);
  o.x = s[0];
  o.y = s[1];
  o.yaw = s[2];
  if (strategy_given) o.strategy = f.strategy;
  if (alpha_given) o.alpha = f.alpha;
  if (max_scans_given) o.max_scans = f.max_scans;
  if (f.print_config) {
    resolve_defaults(o);
    std::cout << config::print_config(explore_config(o, robot::load_robot_model(o.robot)))
              << "# explore keeps one traversability and one travel cost: pipeline.traversability\n"
                 "# and planner.traversability, exploration.travel.cost and planner.cost are one\n"
                 "# value each (set either); planner.footprint's width and robot_height size the\n"
                 "# traversability's robot_radius and robot_height unless those are set too.\n";
    return;
  }
  const ExploreRun r = run_explore(o);
  const exploration::ExplorationResult& e = r.result;
  std::printf("terminated: %s%s%s\n", e.terminated_reason.c_str(), e.detail.empty() ? "" : ": ",
              e.detail.c_str());
  std::printf("distance %.1f m, viewpoints %d, scans %d, decisions %d, patches %zu\n", e.distance,
              e.viewpoints, e.scans, e.decisions,
              r.scans.empty() ? std::size_t{0} : r.scans.back().patches);
  std::printf(
      "coverage %.3f of %zu reachable ground-truth patches, map RMSE %.3f m, localization APE %.3f "
      "m\n",
      r.coverage, r.reference_patches, r.map_error.rmse, r.localization_ape);
  std::printf(
      "falls %d, collisions %d; compute %.1f s (the robot's driving and scanning excluded), "
      "%.1f s in all\n",
      e.falls, e.collisions, e.compute_seconds, r.wall_seconds);
  std::printf("wrote %s\n", o.out.c_str());
  if (e.terminated_reason == "interrupted") {
    throw std::runtime_error("interrupted after " + std::to_string(e.scans) +
                             " scans; wrote the outputs to " + o.out);
  }
  if (e.terminated_reason == "robot error") {
    throw std::runtime_error("the run failed after " + std::to_string(e.scans) + " scans (" +
                             e.detail + "); wrote the outputs to " + o.out);
  }
  if (e.terminated_reason == "fall" || e.terminated_reason == "collision") {
    throw std::runtime_error("the robot stopped on a " + e.terminated_reason + ": " + e.detail);
  }
}

}  // namespace

void add_explore(CLI::App& app) {
  auto f = std::make_shared<ExploreFlags>();
  CLI::App* cmd = app.add_subcommand(
      "explore",
      "Explore a simulated world by itself until nothing is left to learn (the main job)");
  cmd->add_option("--world", f->options.world, "SDF world (default: data/worlds/indoor.sdf)");
  cmd->add_option("--robot", f->options.robot, "URDF robot (default: data/robots/pioneer2at.urdf)");
  cmd->add_option("--start", f->start, "Start x,y,yaw in the world [m, rad] (default 0,0,0)");
  cmd->add_option("--config", f->options.config,
                  "YAML file overriding parameters (see --print-config)")
      ->check(CLI::ExistingFile);
  auto* strategy = cmd->add_option("--strategy", f->strategy,
                                   "paper | nearest-frontier | max-gain (default paper)")
                       ->check(CLI::IsMember({"paper", "nearest-frontier", "max-gain"}));
  auto* alpha =
      cmd->add_option("--alpha", f->alpha,
                      "Weight of information gain against travel cost, paper eq. 4 (0.55)")
          ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--seed", f->options.seed, "Seed of the robot's noise and of the sampling (1)")
      ->check(seed_number());
  auto* max_scans = cmd->add_option("--max-scans", f->max_scans, "End after this many scans (200)")
                        ->check(positive_number());
  cmd->add_flag("--no-noise", f->options.no_noise, "Exact odometry and laser");
  cmd->add_flag("--quiet", f->options.quiet, "No line per decision");
  cmd->add_option("--out", f->options.out, "Output folder (default out/explore)");
  cmd->add_flag("--force", f->options.force, "Replace the run an --out folder already holds");
  cmd->add_flag("--log", f->options.write_log,
                "Also write the scans, odometry and ground truth as a scan log in OUT/log "
                "(for strata build-map)");
  cmd->add_flag("--print-config", f->print_config,
                "Print the configuration the run would use as YAML, and exit");
  cmd->callback([f, strategy, alpha, max_scans] {
    run(*f, strategy->count() > 0, alpha->count() > 0, max_scans->count() > 0);
  });
}

}  // namespace strata::apps
