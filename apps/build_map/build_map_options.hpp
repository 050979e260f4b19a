#pragma once
/// @file What `strata build-map` is asked to do.

#include <optional>
#include <strata/data/scan_source.hpp>
#include <string>
#include <vector>

namespace strata::apps {

struct BuildMapOptions {
  data::SourceFormat format = data::SourceFormat::scan_log;
  std::string source_dir;   ///< --log, --3dtk, --kitti or --pcd
  std::string trajectory;   ///< --trajectory (PCD folders)
  std::string out;          ///< Output folder.
  std::optional<double> resolution;  ///< --resolution; else the configuration's.
  std::string config;       ///< --config YAML file; empty: none.
  bool no_register = false;
  bool no_loops = false;
  bool force = false;       ///< Replace an earlier run in `out`.
  bool progress = true;     ///< Progress on stderr.
};

/// The files of a run, in the order they are written (summary.json last).
const std::vector<std::string>& build_map_outputs();

}  // namespace strata::apps
