#pragma once
/// @file `strata build-map`: every scan of a source through the mapping pipeline, then the
/// outputs (map.mls, map.ply, map_height.png, map_traversability.png, trajectory.tum, graph.g2o,
/// report.html, summary.json), each written atomically once all scans are in.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <strata/data/scan_source.hpp>
#include <strata/estimation/mapping_pipeline.hpp>
#include <string>
#include <vector>

#include "build_map/build_map_options.hpp"
#include "config/stack_config.hpp"

namespace strata::apps {

/// A scan the pipeline took.
struct BuiltScan {
  std::size_t index = 0;  ///< In the source.
  std::string name;
  double stamp = 0.0;
  estimation::ScanVerdict verdict = estimation::ScanVerdict::first;
  std::string reason;  ///< Why registration was rejected.
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();  ///< The source's pose.
  std::optional<Eigen::Isometry3d> T_world_base_true;
};

/// A scan that could not be read.
struct SkippedScan {
  std::size_t index = 0;
  std::string file;
  std::string reason;  ///< The one-line error, naming the file.
};

struct BuildMapResult {
  BuildMapOptions options;
  data::SourceInfo source;
  std::size_t source_scans = 0;
  config::StackConfig config;      ///< What the pipeline ran with.
  std::vector<std::string> notes;  ///< Source-specific choices.
  std::vector<BuiltScan> scans;    ///< In order; scan k is pose-graph node k.
  std::vector<SkippedScan> skipped;
  estimation::PipelineCounts counts;
  std::vector<Eigen::Isometry3d> trajectory;  ///< Corrected T_map_base of scans[k].
  std::size_t patches = 0;
  double read_seconds = 0.0, output_seconds = 0.0, wall_seconds = 0.0;
  std::optional<std::size_t> peak_memory_bytes;
  bool interrupted = false;
  std::string signal;                ///< "SIGINT" or "SIGTERM" when interrupted.
  std::vector<std::string> written;  ///< Output files, in the order written.
};

/// Whether this build reads ROS bags (strata::ros was built: ROS 1 was installed).
bool build_map_reads_rosbags();

/// The configuration a run of `options` uses (what --print-config prints): opens the source to
/// learn what it says about its sensor when a source is given.
config::StackConfig build_map_effective_config(const BuildMapOptions& options,
                                               std::vector<std::string>* notes = nullptr);

/// Runs build-map. A scan that cannot be read is named on stderr, skipped and counted; SIGINT or
/// SIGTERM stops after the current scan, and the outputs are written for what was processed
/// (result.interrupted).
/// @throws data::ParseError naming file and line for a source that cannot be opened (a
/// trajectory with too few poses, an unparsable line, a bag without the topic or a frame);
/// config::ConfigError; std::runtime_error for a bag when built without ROS; std::runtime_error
/// when --out already holds a run (without --force), when no scan could be read, or when an
/// output cannot be written.
BuildMapResult run_build_map(const BuildMapOptions& options);

}  // namespace strata::apps
