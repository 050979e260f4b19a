#include "build_map/build_map_outputs.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_file.hpp>

#include "run/peak_memory.hpp"

namespace strata::apps {
namespace {

using Clock = std::chrono::steady_clock;

// The ground truth in the map frame, when every scan has one: the map frame is the first
// scan's source pose, so truth_k' = T_map_base_0 T_true_0^-1 T_true_k.
std::optional<std::vector<Eigen::Isometry3d>> truth_in_map_frame(const BuildMapResult& r) {
  if (r.scans.empty()) return std::nullopt;
  for (const BuiltScan& s : r.scans) {
    if (!s.T_world_base_true) return std::nullopt;
  }
  const Eigen::Isometry3d T_map_world =
      r.trajectory.front() * r.scans.front().T_world_base_true->inverse();
  std::vector<Eigen::Isometry3d> out;
  for (const BuiltScan& s : r.scans) out.push_back(T_map_world * *s.T_world_base_true);
  return out;
}

}  // namespace

void write_build_map_outputs(BuildMapResult& r, const estimation::MappingPipeline& pipeline) {
  const auto t0 = Clock::now();
  const std::filesystem::path out(r.options.out);
  const auto path = [&](const std::string& name) {
    r.written.push_back(name);
    return (out / name).string();
  };
  mapping::MlsMap map = pipeline.map();
  map.shrink_to_fit();
  mapping::save_map(path("map.mls"), map);
  mapping::export_ply(map, path("map.ply"));
  for (const std::string name : {"map_height.png", "map_traversability.png"}) {
    try {
      if (name == "map_height.png") {
        mapping::export_height_png(map, (out / name).string());
      } else {
        mapping::export_traversability_png(map, pipeline.traversability(), (out / name).string());
      }
      r.written.push_back(name);
    } catch (const std::invalid_argument& e) {  // an empty map, or wider than a PNG may be
      r.notes.push_back(name + " not written: " + e.what());
    }
  }
  data::Trajectory trajectory;
  for (std::size_t k = 0; k < r.scans.size(); ++k) {
    trajectory.poses.push_back(data::StampedPose::from(r.scans[k].stamp, r.trajectory[k]));
  }
  data::write_tum(path("trajectory.tum"), trajectory);
  estimation::write_g2o(path("graph.g2o"), pipeline.graph());

  estimation::PoseGraphReportParams rp;
  rp.optimize = false;  // the pipeline optimised it; the report judges its poses
  rp.solve = r.config.pipeline.graph;
  const estimation::PoseGraphReport report =
      estimation::make_report(pipeline.graph(), rp, truth_in_map_frame(r));
  data::write_file_atomically(path("report.html"), estimation::report_html(report));

  r.peak_memory_bytes = peak_memory_bytes();
  r.output_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.wall_seconds += r.output_seconds;
  r.written.push_back("summary.json");
  data::write_file_atomically((out / "summary.json").string(), build_map_summary_json(r, report));
}

}  // namespace strata::apps
