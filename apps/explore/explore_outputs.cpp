#include "explore/explore_outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <strata/data/atomic_file.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/estimation/pose_graph_report.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/viewer/run_report.hpp>

#include "run/peak_memory.hpp"

namespace strata::apps {
namespace {

mapping::ExplorationStateFn state_fn(const exploration::ExplorationLayer& layer) {
  return [&layer](mapping::PatchRef ref) {
    return layer.state(ref).value_or(mapping::ExplorationState::unexplored);
  };
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

std::string metrics_csv(const ExploreRun& run) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "time,distance,scans,viewpoints,patches,coverage,scan,at_viewpoint,verdict,loop_closures,"
         "rebuilt\n";
  for (const ScanRow& r : run.scans) {
    out << r.time << ',' << r.distance << ',' << r.scan + 1 << ',' << r.viewpoints << ','
        << r.patches << ',' << r.coverage << ',' << r.scan << ',' << (r.at_viewpoint ? 1 : 0) << ','
        << r.verdict << ',' << r.loop_closures << ',' << (r.rebuilt ? 1 : 0) << '\n';
  }
  return out.str();
}

std::string decisions_csv(const ExploreRun& run) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "decision,scan,x,y,z,gain,cost,utility,candidates,seconds,evaluated,clusters,plan,message,"
         "frontier_seconds,travel_seconds,candidate_seconds,gain_seconds,plan_seconds,"
         "confirm_seconds\n";
  for (const DecisionRow& r : run.decisions) {
    if (!r.chosen) continue;  // the last decision, which found nothing, is in summary.json
    out << r.decision << ',' << r.scan << ',' << r.viewpoint.x() << ',' << r.viewpoint.y() << ','
        << r.viewpoint.z() << ',' << r.gain << ',' << r.cost << ',' << r.utility << ','
        << r.candidates << ',' << r.seconds << ',' << r.evaluated << ',' << r.clusters << ','
        << csv_text(r.plan_status) << ',' << csv_text(r.plan_message) << ',' << r.frontier_s << ','
        << r.travel_s << ',' << r.candidates_s << ',' << r.gain_s << ',' << r.plan_s << ','
        << r.confirm_s << '\n';
  }
  return out.str();
}

std::string paths_json(const ExploreRun& run) {
  nlohmann::json paths = nlohmann::json::array();
  for (const DecisionRow& r : run.decisions) {
    if (!r.chosen || r.path.empty()) continue;
    nlohmann::json w = nlohmann::json::array();
    for (const Eigen::Vector3d& p : r.path) w.push_back({p.x(), p.y(), p.z()});
    paths.push_back({{"decision", r.decision}, {"waypoints", w}});
  }
  return nlohmann::json{{"paths", paths}}.dump() + "\n";
}

}  // namespace

std::string result_summary_json(const exploration::ExplorationResult& r, std::size_t patches,
                                const config::StackConfig& config,
                                const std::function<void(nlohmann::json&)>& more) {
  const auto& ds = r.decision_seconds;
  const double mean =
      ds.empty() ? 0.0
                 : std::accumulate(ds.begin(), ds.end(), 0.0) / static_cast<double>(ds.size());
  const double max = ds.empty() ? 0.0 : *std::max_element(ds.begin(), ds.end());
  nlohmann::json j{
      {"terminated_reason", r.terminated_reason},
      {"detail", r.detail},
      {"distance_m", r.distance},
      {"viewpoints", r.viewpoints},
      {"scans", r.scans},
      {"decisions", r.decisions},
      {"patches", patches},
      {"falls", r.falls},
      {"collisions", r.collisions},
      {"replans", r.replans},
      {"stalled_goals", r.stalled_goals},
      {"tilt_disagreements", r.tilt_disagreements},
      {"turned_registrations", r.turned_registrations},
      {"held_registrations", r.held_registrations},
      {"back_outs", r.back_outs},
      {"localizations", r.localizations},
      {"localizations_applied", r.localizations_applied},
      {"decision_seconds_mean", mean},
      {"decision_seconds_max", max},
      {"compute_seconds", r.compute_seconds},
      {"strategy", exploration::to_string(config.exploration.utility.strategy)},
      {"alpha", exploration::strategy_alpha(config.exploration.utility)},
  };
  if (const auto peak = peak_memory_bytes()) j["peak_memory_bytes"] = *peak;
  if (more) more(j);
  return j.dump(2) + "\n";
}

std::string explore_summary_json(const ExploreRun& run) {
  return result_summary_json(run.result, run.scans.empty() ? 0 : run.scans.back().patches,
                             run.config, [&](nlohmann::json& j) {
                               j["coverage"] = run.coverage;
                               j["reference_patches"] = run.reference_patches;
                               j["map_rmse_m"] = run.map_error.rmse;
                               j["map_error_matched_patches"] = run.map_error.matched;
                               j["wall_seconds"] = run.wall_seconds;
                               j["localization_ape_m"] = run.localization_ape;
                               j["world"] = run.options.world;
                               j["robot"] = run.options.robot;
                               j["seed"] = run.options.seed;
                             });
}
void write_explore_outputs(ExploreRun& run, const exploration::Explorer& explorer) {
  const std::filesystem::path out(run.options.out);
  const auto path = [&](const std::string& name) {
    run.written.push_back(name);
    return (out / name).string();
  };
  const estimation::MappingPipeline& pipeline = explorer.pipeline();
  mapping::MlsMap map = pipeline.map();
  map.shrink_to_fit();
  mapping::save_map(path("map.mls"), map);
  mapping::export_ply(map, path("map.ply"));
  const mapping::ExplorationStateFn state = state_fn(explorer.layer());
  mapping::ExplorationOverlay overlay;
  overlay.trajectory = run.result.odometry_path;
  overlay.scan_positions = run.result.scan_positions;
  overlay.viewpoints = run.result.viewpoints_chosen;
  if (map.patch_count() > 0) {
    mapping::export_height_png(pipeline.map(), path("map_height.png"));
    mapping::export_traversability_png(pipeline.map(), pipeline.traversability(),
                                       path("map_traversability.png"));
    mapping::export_exploration_png(pipeline.map(), state, path("map_exploration.png"), overlay);
  }
  data::Trajectory estimate, truth;
  std::vector<Eigen::Isometry3d> truth_poses;
  for (const ScanRow& s : run.scans) {
    estimate.poses.push_back(data::StampedPose::from(s.stamp, s.T_map_base));
    truth.poses.push_back(data::StampedPose::from(s.stamp, s.T_map_base_true));
    truth_poses.push_back(s.T_map_base_true);
  }
  data::write_tum(path("trajectory.tum"), estimate);
  data::write_tum(path("ground_truth.tum"), truth);
  data::write_file_atomically(path("metrics.csv"), metrics_csv(run));
  data::write_file_atomically(path("decisions.csv"), decisions_csv(run));
  data::write_file_atomically(path("paths.json"), paths_json(run));
  estimation::write_g2o(path("graph.g2o"), pipeline.graph());

  estimation::PoseGraphReportParams rp;
  rp.optimize = false;
  rp.solve = run.config.pipeline.graph;
  viewer::RunReportOptions ro;
  ro.state = state;
  ro.title = "strata explore: " + std::filesystem::path(run.options.world).filename().string();
  ro.pose_graph_html =
      estimation::report_html(estimation::make_report(pipeline.graph(), rp, truth_poses));
  viewer::write_run_report(out.string(), ro);
  run.written.push_back("report.html");
  run.written.push_back("summary.json");
  data::write_file_atomically((out / "summary.json").string(), explore_summary_json(run));
}

}  // namespace strata::apps
