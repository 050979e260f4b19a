// Mapping-pipeline benchmark (issue 8): seconds per scan of the whole pipeline by stage on the
// 3DTK scans and on a 100-scan simulated campus log, that log's APE and map error against the
// simulator's ground truth, and the delta update of every derived layer after one scan against
// recomputing it. The pipeline is configured as `strata build-map` configures it for each source.
// Usage: pipeline_bench [--repeat N] [--scans 100] [--log DIR] [--config FILE.yaml] [--json FILE]

#include "pipeline_bench.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <strata/data/atomic_file.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <thread>

#include "bench_flags.hpp"
#include "build_map/build_map_config.hpp"

namespace strata::bench {

Clocks clocks_now() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto tv = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return {
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(),
      tv(u.ru_utime) + tv(u.ru_stime)};
}

Clocks operator-(const Clocks& a, const Clocks& b) { return {a.wall - b.wall, a.cpu - b.cpu}; }

std::string& config_file() {
  static std::string path;
  return path;
}

PipelineRun run_source(const std::string& dir, data::SourceFormat format,
                       const std::function<void(estimation::MappingPipelineParams&)>& tweak) {
  data::ScanSourceOptions so;
  so.format = format;
  const auto source = data::open_scan_source(dir, so);
  apps::config::StackConfig config;
  std::vector<std::string> notes;
  apps::apply_source_profile(source->info(), config, notes);
  if (!config_file().empty()) apps::config::load_config(config_file(), config);
  if (tweak) tweak(config.pipeline);
  estimation::MappingPipeline pipeline(config.pipeline);
  PipelineRun run;
  double points = 0;
  for (std::size_t i = 0; i < source->size(); ++i) {
    data::SourceScan s = source->read(i);
    estimation::ScanInput in;
    points += static_cast<double>(s.scan.points.size());
    in.points_sensor = std::move(s.scan.points);
    in.T_odom_base = s.T_odom_base;
    in.T_base_sensor = s.T_base_sensor;
    in.stamp = s.scan.stamp;
    run.odometry.push_back(s.T_odom_base);
    run.truth.push_back(s.T_world_base_true);
    const Clocks t0 = clocks_now();
    estimation::ScanReport r = pipeline.add_scan(in);
    const Clocks dt = clocks_now() - t0;
    run.time.wall += dt.wall;
    run.time.cpu += dt.cpu;
    run.deltas.push_back(std::move(r.delta));
  }
  const Clocks t0 = clocks_now();
  pipeline.finish();
  const Clocks dt = clocks_now() - t0;
  run.time.wall += dt.wall;
  run.time.cpu += dt.cpu;
  run.scans = source->size();
  run.mean_points = points / static_cast<double>(run.scans);
  run.counts = pipeline.counts();
  run.trajectory = pipeline.trajectory();
  run.map = pipeline.map();
  return run;
}

nlohmann::json stage_table(const std::string& name, const PipelineRun& run) {
  const estimation::StageSeconds& s = run.counts.seconds;
  const double n = static_cast<double>(run.scans);
  const std::vector<std::pair<const char*, double>> stages = s.named();
  std::printf("%s: %zu scans of %.0f points on average\n", name.c_str(), run.scans,
              run.mean_points);
  nlohmann::json per_scan;
  for (const auto& [stage, seconds] : stages) {
    std::printf("  %-14s %8.4f s per scan\n", stage, seconds / n);
    per_scan[stage] = seconds / n;
  }
  std::printf(
      "  %-14s %8.4f s per scan wall, %.4f s CPU (target <= 0.15 s per 80,000-point scan)\n",
      "whole", run.time.wall / n, run.time.cpu / n);
  return {{"scans", run.scans},
          {"points_per_scan", run.mean_points},
          {"seconds_per_scan_by_stage", per_scan},
          {"seconds_per_scan", run.time.wall / n},
          {"cpu_seconds_per_scan", run.time.cpu / n}};
}

nlohmann::json bench_3dtk(const std::string& data_dir, int repeat) {
  const std::string dir = data_dir + "/3dtk_dat_three_scans";
  if (!std::filesystem::is_directory(dir)) {
    std::printf("3DTK: skipped (no %s)\n\n", dir.c_str());
    return nullptr;
  }
  std::vector<Eigen::Isometry3d> frames;
  for (int i = 0; i < 3; ++i) {
    frames.push_back(data::read_3dtk_last_frame(dir + "/slam6d_2009_frames/" +
                                                data::threedtk_file_name(i, "frames")));
  }
  nlohmann::json out;
  const std::vector<std::pair<std::string, std::function<void(estimation::MappingPipelineParams&)>>>
      variants = {{"3DTK, build-map (scans target, joint refinement)", {}},
                  {"3DTK, scans target without the joint refinement",
                   [](estimation::MappingPipelineParams& p) { p.metascan.refinement_rounds = 0; }},
                  {"3DTK, scan-to-map registration", [](estimation::MappingPipelineParams& p) {
                     p.registration_target = estimation::RegistrationTarget::map;
                     p.metascan.refinement_rounds = 0;
                   }}};
  for (const auto& [name, tweak] : variants) {
    PipelineRun best;
    for (int k = 0; k < repeat; ++k) {
      PipelineRun r = run_source(dir, data::SourceFormat::threedtk, tweak);
      if (k == 0 || r.time.wall < best.time.wall) best = std::move(r);
    }
    nlohmann::json j = stage_table(name, best);
    double worst_t = 0, worst_r = 0;
    for (std::size_t i = 1; i < best.trajectory.size(); ++i) {
      const Eigen::Isometry3d d = (frames[0].inverse() * frames[i]).inverse() *
                                  (best.trajectory[0].inverse() * best.trajectory[i]);
      worst_t = std::max(worst_t, d.translation().norm());
      worst_r = std::max(worst_r, Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI);
    }
    std::printf("  against the slam6d frames (from the .pose guesses): worst %.2f cm, %.3f deg\n\n",
                100 * worst_t, worst_r);
    j["slam6d_worst_translation_m"] = worst_t;
    j["slam6d_worst_rotation_deg"] = worst_r;
    out[name] = j;
  }
  return out;
}

}  // namespace strata::bench

int main(int argc, char** argv) {
  using namespace strata;
  const bench::Flags flags(argc, argv,
                           {{"--repeat", "3"},
                            {"--scans", "100"},
                            {"--log", ""},
                            {"--config", ""},
                            {"--json", "pipeline_bench.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("pipeline_bench") << "\n";
    return 2;
  }
  const int repeat = std::max(1, flags.integer("--repeat"));
  bench::config_file() = flags.text("--config");
  std::string log_dir = flags.text("--log");
  // The kept log is reused when present, so its default folder names its length: a 20-scan log
  // of a quick run must not stand in for the 100 scans of a full one.
  if (log_dir.empty()) {
    log_dir = (std::filesystem::temp_directory_path() /
               ("strata_pipeline_bench_campus_" + std::to_string(flags.integer("--scans"))))
                  .string();
  }
  std::printf(
      "strata mapping-pipeline benchmark: %u hardware threads; the pipeline runs on one thread "
      "(Ceres with "
      "1 thread), the simulator casts rays on all of them\n\n",
      std::thread::hardware_concurrency());
  nlohmann::json j;
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["pipeline_threads"] = 1;
  j["threedtk"] = bench::bench_3dtk(bench::default_data_dir(), repeat);
  bench::PipelineRun campus;
  j["campus"] = bench::bench_campus(log_dir, flags.integer("--scans"), campus);
  j["layers"] = bench::bench_layers(log_dir, campus, std::max(repeat, 5));
  data::write_file_atomically(flags.text("--json"), j.dump(2) + "\n");
  std::printf("campus log kept in %s (--log DIR reuses it)\nwrote %s\n", log_dir.c_str(),
              flags.text("--json").c_str());
  return 0;
}
