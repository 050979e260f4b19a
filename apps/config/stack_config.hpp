#pragma once
/// @file The configuration of the whole stack: every parameter struct, as one YAML file sets it.
///
///     pipeline:   estimation::MappingPipelineParams (map, insert, traversability, preprocess,
///                 registration.coarse/refine, mcl, acceptance, loops, odometry_noise, graph, ...)
///     planner:    planning::PlannerParams (cost, footprint)
///     exploration: exploration::ExplorationParams (frontier, travel, candidates, gain, utility,
///                 scan_pattern)
///     loop:       exploration::LoopParams (scans on the way, limits)
///     sim:
///       robot:         sim::SimRobotParams (odometry, lidar)
///       drive:         sim::ScanDriveParams (pattern)
///       ground_truth:  sim::GroundTruthParams (map)
///
/// A module that brings a parameter struct adds a member here, one `v.section("key", member)` line
/// to visit(StackConfig&) and a visit() function for its struct (see visitor.hpp); loading,
/// printing, unknown-key errors and validation then come with it.

#include <string>

#include "visit_estimation.hpp"
#include "visit_exploration.hpp"
#include "visit_planning.hpp"
#include "visit_sim.hpp"
#include "visitor.hpp"
#include "yaml_config.hpp"

namespace strata::apps::config {

struct SimConfig {
  sim::SimRobotParams robot;
  sim::ScanDriveParams drive;
  sim::GroundTruthParams ground_truth;
};

struct StackConfig {
  estimation::MappingPipelineParams pipeline;
  planning::PlannerParams planner;
  exploration::ExplorationParams exploration;
  exploration::LoopParams loop;
  SimConfig sim;
};

void visit(Visitor& v, SimConfig& c);
void visit(Visitor& v, StackConfig& c);

/// Overrides the fields of `config` that the YAML file `path` names; `given`, when not null,
/// receives the paths of the keys it gave (apply_yaml).
/// @throws ConfigError (yaml_config.hpp) naming file, line and key.
void load_config(const std::string& path, StackConfig& config, KeySet* given = nullptr);

/// `config` as YAML, every key; load_config() of it into a default StackConfig gives `config`.
std::string print_config(const StackConfig& config);

}  // namespace strata::apps::config
