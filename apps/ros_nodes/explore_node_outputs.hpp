#pragma once
/// @file What strata_explore_node writes: the map (map.mls, map.ply), the estimated trajectory
/// (trajectory.tum, one pose per scan in the map frame, stamped with the scans' robot times) and
/// summary.json; every file atomically. With no ground truth on a real robot there is no coverage,
/// map error or APE in the summary.

#include <strata/exploration/explorer.hpp>
#include <string>
#include <vector>

#include "config/stack_config.hpp"

namespace strata::apps {

const std::vector<std::string>& explore_node_outputs();

/// Writes map.mls into `dir` (made when missing) and returns its path.
std::string save_map_now(const exploration::Explorer& explorer, const std::string& dir);

void write_explore_node_outputs(const std::string& dir, const exploration::Explorer& explorer,
                                const exploration::ExplorationResult& result,
                                const config::StackConfig& config,
                                const std::vector<double>& scan_stamps);

}  // namespace strata::apps
