#include "build_map/build_map_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <strata/data/parse_error.hpp>

#ifdef STRATA_HAVE_ROS
#include <strata/ros/bag_source.hpp>
#endif

#include "build_map/build_map_config.hpp"
#include "build_map/build_map_outputs.hpp"
#include "run/interrupt.hpp"
#include "run/output_folder.hpp"
#include "run/peak_memory.hpp"
#include "run/progress.hpp"

namespace strata::apps {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::unique_ptr<data::ScanSource> open_rosbag(const BuildMapOptions& o) {
#ifdef STRATA_HAVE_ROS
  const RosbagSourceFlags& f = o.rosbag;
  ros::BagSourceOptions b;
  b.cloud_topic = f.cloud_topic;
  b.scan_topic = f.scan_topic;
  b.odom_topic = f.odom_topic;
  b.odom_frame = f.odom_frame;
  b.base_frame = f.base_frame;
  b.sensor_frame = f.sensor_frame;
  b.max_line_gap = f.max_line_gap;
  b.base_height = f.base_height;
  b.sensor = f.sensor;
  return ros::open_rosbag(o.source_dir, b);
#else
  throw std::runtime_error("cannot read " + o.source_dir +
                           ": this strata was built without ROS (install ROS 1 with "
                           "scripts/install_deps.sh and rebuild)");
#endif
}

std::unique_ptr<data::ScanSource> open_source(const BuildMapOptions& o) {
  if (o.format == data::SourceFormat::rosbag) return open_rosbag(o);
  data::ScanSourceOptions so;
  so.format = o.format;
  so.trajectory = o.trajectory;
  return data::open_scan_source(o.source_dir, so);
}

estimation::ScanInput pipeline_input(data::SourceScan&& s) {
  estimation::ScanInput in;
  in.points_sensor = std::move(s.scan.points);
  in.T_odom_base = s.T_odom_base;
  in.T_base_sensor = s.T_base_sensor;
  in.stamp = s.scan.stamp;
  in.name = s.name;
  return in;
}

}  // namespace

bool build_map_reads_rosbags() {
#ifdef STRATA_HAVE_ROS
  return true;
#else
  return false;
#endif
}

config::StackConfig build_map_effective_config(const BuildMapOptions& o,
                                               std::vector<std::string>* notes) {
  std::vector<std::string> ignored;
  if (o.source_dir.empty()) return build_map_config(o, nullptr, notes ? *notes : ignored);
  const auto source = open_source(o);
  return build_map_config(o, &source->info(), notes ? *notes : ignored);
}

BuildMapResult run_build_map(const BuildMapOptions& o) {
  const auto t_start = Clock::now();
  BuildMapResult r;
  r.options = o;
  const auto source = open_source(o);
  r.source = source->info();
  r.source_scans = source->size();
  r.config = build_map_config(o, &r.source, r.notes);
  prepare_output_folder(o.out, build_map_outputs(), o.force);
  // Scans are kept beside the outputs (not in a RAM-backed /tmp) and removed with the pipeline.
  estimation::MappingPipelineParams params = r.config.pipeline;
  if (params.scratch_dir.empty()) {
    params.scratch_dir = (std::filesystem::path(o.out) / ".scratch").string();
    std::error_code ec;
    std::filesystem::remove_all(params.scratch_dir, ec);  // left by a killed run
  }
  struct RemoveScratch {
    std::string dir;
    bool own;
    ~RemoveScratch() {
      std::error_code ec;
      if (own) std::filesystem::remove_all(dir, ec);
    }
  } scratch{params.scratch_dir, r.config.pipeline.scratch_dir.empty()};
  estimation::MappingPipeline pipeline(params);

  const InterruptRequest interrupt;
  Progress progress(r.source_scans, "build-map", "scans");
  // A scan log's localization lines go to the pipeline where the run had them: those stamped
  // before a scan, before that scan.
  // The first line after the last scan waits here for its scan, read once.
  std::size_t next_line = 0;
  std::optional<data::SourceScan> waiting;
  const auto warn_line = [&](const std::exception& e) {
    if (o.progress) progress.message(std::string("strata: warning: skipped a line: ") + e.what());
  };
  const auto localize_before = [&](double stamp) {
    while (waiting || next_line < source->line_count()) {
      // A line that cannot be read or used is skipped with a warning; the scans go on.
      try {
        if (!waiting) waiting = source->read_line(next_line++);
        if (waiting->scan.stamp >= stamp) return;
        data::SourceScan line = std::move(*waiting);
        waiting.reset();
        pipeline.localize(pipeline_input(std::move(line)));
      } catch (const data::ParseError& e) {
        warn_line(e);
      } catch (const std::invalid_argument& e) {  // a pose no robot gives
        warn_line(e);
      }
    }
  };
  // A skipped scan is a warning once a scan was used; while none was, the warnings wait, so that
  // a log none of whose scans can be used ends with the one line of its error.
  std::size_t warned = 0;
  const auto flush_skips = [&] {
    for (; o.progress && warned < r.skipped.size(); ++warned) {
      const SkippedScan& k = r.skipped[warned];
      progress.message("strata: warning: skipped scan " + std::to_string(k.index) + ": " +
                       k.reason);
    }
  };
  const auto skip = [&](std::size_t i, const std::exception& e) {
    r.skipped.push_back({i, source->name(i), e.what()});
    if (!r.scans.empty()) flush_skips();
  };
  for (std::size_t i = 0; i < r.source_scans; ++i) {
    if (InterruptRequest::requested()) break;
    auto t = Clock::now();
    data::SourceScan s;
    try {
      s = source->read(i);
    } catch (const data::ParseError& e) {
      r.read_seconds += since(t);
      skip(i, e);
      continue;
    }
    r.read_seconds += since(t);
    BuiltScan b;
    b.index = i;
    b.name = s.name;
    b.stamp = s.scan.stamp;
    b.T_odom_base = s.T_odom_base;
    b.T_world_base_true = s.T_world_base_true;
    estimation::ScanReport rep;
    try {
      localize_before(s.scan.stamp);
      rep = pipeline.add_scan(pipeline_input(std::move(s)));
    } catch (const std::invalid_argument& e) {  // points or poses no sensor gives: corrupt
      skip(i, e);
      continue;
    }
    flush_skips();
    if (o.progress && !rep.warning.empty())
      progress.message("strata: warning: scan " + std::to_string(i) + ": " + rep.warning);
    b.verdict = rep.verdict;
    b.reason = rep.reason;
    r.scans.push_back(std::move(b));
    if (o.progress) {
      progress.update(i + 1, r.scans.back().name + " " + estimation::to_string(rep.verdict) +
                                 (rep.loop_closures ? ", loop closed" : ""));
    }
  }
  if (o.progress) progress.finish();
  r.interrupted = InterruptRequest::requested();
  if (r.interrupted) r.signal = InterruptRequest::signal_name();
  if (r.scans.empty()) {
    const std::string first = r.skipped.empty() ? "" : "; the first: " + r.skipped[0].reason;
    throw std::runtime_error(r.interrupted
                                 ? "interrupted by " + r.signal + " before the first scan"
                                 : "no scan of " + o.source_dir + " could be read (" +
                                       std::to_string(r.skipped.size()) + " skipped" + first + ")");
  }
  pipeline.finish();
  r.counts = pipeline.counts();
  r.trajectory = pipeline.trajectory();
  r.patches = pipeline.map().patch_count();
  r.wall_seconds = since(t_start);  // write_build_map_outputs adds its own time
  write_build_map_outputs(r, pipeline);
  return r;
}

}  // namespace strata::apps
