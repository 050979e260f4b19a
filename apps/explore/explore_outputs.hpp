#pragma once
/// @file The outputs of `strata explore`, each written atomically, summary.json last.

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

}  // namespace strata::apps
