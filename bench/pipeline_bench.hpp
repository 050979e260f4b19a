#pragma once
// Parts of pipeline_bench: each runs one measurement and returns its JSON.

#include <nlohmann/json.hpp>
#include <strata/data/scan_source.hpp>
#include <strata/estimation/mapping_pipeline.hpp>
#include <string>
#include <vector>

namespace strata::bench {

/// Wall and CPU (this process, all threads) seconds.
struct Clocks {
  double wall = 0.0, cpu = 0.0;
};
Clocks clocks_now();
Clocks operator-(const Clocks& a, const Clocks& b);

/// What one pass of a source through the pipeline gave.
struct PipelineRun {
  std::size_t scans = 0;
  double mean_points = 0.0;  ///< Raw points per scan.
  estimation::PipelineCounts counts;
  Clocks time;  ///< add_scan() and finish() only (reading the scans excluded).
  std::vector<Eigen::Isometry3d> trajectory;
  std::vector<std::optional<Eigen::Isometry3d>> truth;  ///< T_world_base_true per scan.
  std::vector<Eigen::Isometry3d> odometry;              ///< T_odom_base per scan.
  mapping::MlsMap map;
  std::vector<mapping::MapDelta> deltas;  ///< ScanReport::delta of each scan.
};

/// The --config file of the benchmark (empty: none), loaded after each source's profile.
std::string& config_file();

/// Opens `dir` as build-map does (its source profile and --config, so the same configuration)
/// and runs every scan through a MappingPipeline; `tweak` may change the parameters after that.
PipelineRun run_source(const std::string& dir, data::SourceFormat format,
                       const std::function<void(estimation::MappingPipelineParams&)>& tweak = {});

/// Per-stage seconds per scan, wall and CPU, as JSON and printed.
nlohmann::json stage_table(const std::string& name, const PipelineRun& run);

/// The 3DTK three scans (build-map's 3DTK profile, and the pipeline's default scan-to-map
/// registration for comparison), best of `repeat`.
nlohmann::json bench_3dtk(const std::string& data_dir, int repeat);

/// Simulates the 100-scan campus drive into `log_dir` (when it holds no log yet), runs it through
/// the pipeline and measures APE and map height error against the simulator's ground truth;
/// `run` receives the pass for the layer benchmark.
nlohmann::json bench_campus(const std::string& log_dir, int scans, PipelineRun& run);

/// The delta update of every derived layer after one scan against recomputing it, on the map of
/// `run` (scan `k` inserted into the map of the scans before it).
nlohmann::json bench_layers(const std::string& log_dir, const PipelineRun& run, int repeat);

}  // namespace strata::bench
