#pragma once
/// @file The configuration build-map runs with: the stack's defaults, then what the source says
/// about its sensor, then the --config file, then the flags.

#include <strata/data/scan_source.hpp>
#include <string>
#include <vector>

#include "build_map/build_map_options.hpp"
#include "config/stack_config.hpp"

namespace strata::apps {

/// The source-specific settings, each with a note for summary.json:
/// - range limits of insertion and preprocessing, and the range noise, from the source;
/// - MCL only with a robot base on the ground: a scan log that records base_height (which it
///   also sets). 3DTK, KITTI and PCD folders give sensor poses only, so MCL is off;
/// - 3DTK (its `.pose` files are rough guesses of sensor poses, its scans from a tilting laser):
///   registration against the latest scans, one round of joint refinement, wide correction
///   gates (the definition gives the measurements behind the choice). KITTI and PCD folders
///   keep the map registration of the pipeline's defaults.
void apply_source_profile(const data::SourceInfo& info, config::StackConfig& config,
                          std::vector<std::string>& notes);

/// Defaults, apply_source_profile() (when `info` is given), the --config file, then
/// --resolution, --no-register and --no-loops.
/// @throws config::ConfigError from the file; std::invalid_argument when the result is invalid.
config::StackConfig build_map_config(const BuildMapOptions& options, const data::SourceInfo* info,
                                     std::vector<std::string>& notes);

}  // namespace strata::apps
