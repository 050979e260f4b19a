#pragma once
/// @file The outputs of `strata explore`, each written atomically, summary.json last.

#include <functional>
#include <nlohmann/json.hpp>
#include <strata/exploration/explorer.hpp>
#include <string>

#include "explore/explore_run.hpp"

namespace strata::apps {

/// Writes every output of `run` into run.options.out (README "Exploring" lists them), filling
/// run.written. A PNG the map is too large or empty for is left out.
/// @throws std::runtime_error when a file cannot be written.
void write_explore_outputs(ExploreRun& run, const exploration::Explorer& explorer);

/// summary.json of a run.
std::string explore_summary_json(const ExploreRun& run);

/// The keys every exploration summary has (terminated_reason, distance_m, viewpoints, scans,
/// decisions, patches, falls, collisions, replans, stalled_goals, tilt_disagreements,
/// back_outs, decision_seconds_mean / _max, compute_seconds, strategy, alpha,
/// peak_memory_bytes), with what `more` adds, as JSON text.
std::string result_summary_json(const exploration::ExplorationResult& result, std::size_t patches,
                                const config::StackConfig& config,
                                const std::function<void(nlohmann::json&)>& more = {});

}  // namespace strata::apps
