// summary.json of build-map.

#include <nlohmann/json.hpp>
#include <strata/estimation/trajectory_error.hpp>

#include "build_map/build_map_outputs.hpp"

namespace strata::apps {
namespace {

nlohmann::ordered_json stage_seconds(const BuildMapResult& r) {
  const estimation::StageSeconds& s = r.counts.seconds;
  nlohmann::ordered_json j = {{"read", r.read_seconds}};
  for (const auto& [stage, seconds] : s.named()) j[stage] = seconds;
  j["pipeline"] = s.total + s.optimization + s.refinement + s.rebuild;
  j["outputs"] = r.output_seconds;
  j["wall"] = r.wall_seconds;
  return j;
}

nlohmann::ordered_json scan_list(const BuildMapResult& r, bool rejected) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  if (rejected) {
    for (const BuiltScan& s : r.scans) {
      if (s.verdict == estimation::ScanVerdict::rejected) {
        a.push_back({{"index", s.index}, {"file", s.name}, {"reason", s.reason}});
      }
    }
  } else {
    for (const SkippedScan& s : r.skipped) {
      a.push_back({{"index", s.index}, {"file", s.file}, {"reason", s.reason}});
    }
  }
  return a;
}

// APE of the corrected trajectory and of the source's own poses against the ground truth,
// both in the map frame (anchored at the first scan).
nlohmann::ordered_json ground_truth(const BuildMapResult& r,
                                    const estimation::PoseGraphReport& report) {
  if (!report.ground_truth_error) return nullptr;
  std::vector<Eigen::Isometry3d> odometry, truth;
  const Eigen::Isometry3d T_map_world =
      r.trajectory.front() * r.scans.front().T_world_base_true->inverse();
  for (const BuiltScan& s : r.scans) {
    odometry.push_back(s.T_odom_base);
    truth.push_back(T_map_world * *s.T_world_base_true);
  }
  const estimation::TrajectoryError odo = estimation::trajectory_error(odometry, truth);
  return {{"ape_rmse_m", report.ground_truth_error->ape.rmse},
          {"ape_max_m", report.ground_truth_error->ape.max},
          {"rpe_rmse_m", report.ground_truth_error->rpe.rmse},
          {"source_poses_ape_rmse_m", odo.ape.rmse}};
}

}  // namespace

std::string build_map_summary_json(const BuildMapResult& r,
                                   const estimation::PoseGraphReport& report) {
  const estimation::MappingPipelineParams& p = r.config.pipeline;
  const std::size_t n = r.scans.size();
  nlohmann::ordered_json j;
  j["source"] = {
      {"format", data::to_string(r.source.format)},
      {"dir", r.source.dir},
      {"trajectory", r.options.trajectory.empty() ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json(r.options.trajectory)},
      {"scans", r.source_scans}};
  j["scans"] = n;
  j["scans_skipped"] = r.skipped.size();
  j["skipped"] = scan_list(r, false);
  j["points"] = r.counts.points;
  j["patches"] = r.patches;
  j["registered"] = r.counts.registered;
  j["registration_failures"] = r.counts.registration_failures;
  j["turned_registrations"] = r.counts.turned_registrations;
  j["held_registrations"] = r.counts.held_registrations;
  j["rejected"] = scan_list(r, true);
  j["loop_closures"] = r.counts.loop_closures;
  j["loop_candidates"] = r.counts.loop_candidates;
  j["optimizations"] = r.counts.optimizations;
  j["rebuilds"] = r.counts.rebuilds;
  j["refinement_rounds"] = r.counts.refinement_rounds;
  j["refinement_rejected"] = r.counts.refinement_rejected;
  j["seconds"] = stage_seconds(r);
  const double pipeline_s = r.counts.seconds.total + r.counts.seconds.optimization +
                            r.counts.seconds.refinement + r.counts.seconds.rebuild;
  j["seconds_per_scan"] = n ? pipeline_s / static_cast<double>(n) : 0.0;
  j["peak_memory_bytes"] = r.peak_memory_bytes ? nlohmann::ordered_json(*r.peak_memory_bytes)
                                               : nlohmann::ordered_json(nullptr);
  j["options"] = {{"register", p.register_scans},
                  {"loops", p.loops.enabled && p.register_scans},
                  {"mcl", p.use_mcl},
                  {"base_height_m", p.base_height},
                  {"registration_target", estimation::to_string(p.registration_target)},
                  {"coarse_registration",
                   p.registration.coarse.method == estimation::CoarseMethod::none  ? "none"
                   : p.registration.coarse.method == estimation::CoarseMethod::icp ? "icp"
                                                                                   : "gicp"},
                  {"resolution_m", p.map.resolution},
                  {"config", r.options.config.empty() ? nlohmann::ordered_json(nullptr)
                                                      : nlohmann::ordered_json(r.options.config)},
                  {"force", r.options.force}};
  j["notes"] = r.notes;
  j["interrupted"] = r.interrupted;
  j["signal"] = r.interrupted ? nlohmann::ordered_json(r.signal) : nlohmann::ordered_json(nullptr);
  j["graph"] = {{"nodes", report.nodes},
                {"edges", report.edges},
                {"odometry_edges", report.edges_by_kind[0]},
                {"registration_edges", report.edges_by_kind[1]},
                {"loop_closure_edges", report.edges_by_kind[2]},
                {"cost", report.cost_final},
                {"chi2_fraction_above_95", report.chi2_fraction_above_95}};
  j["ground_truth"] = ground_truth(r, report);
  j["outputs"] = r.written;
  return j.dump(2) + "\n";
}

}  // namespace strata::apps
