// Exploration benchmark (issue 9): on a map built from simulated scans of data/worlds/indoor.sdf,
// the time to evaluate one viewpoint with the full 58,644-ray scan pattern (target <= 5 ms on
// 2 cores; the paper: about 25 ms), candidate generation and one whole decision, and the
// explored / frontier layer's update from a scan's delta against its full recomputation.
// Prints a table and writes JSON.
// Usage: exploration_bench [--world FILE] [--robot FILE] [--repeat N] [--json FILE] [--map
// FILE.mls [--at "x,y,yaw;x,y,yaw..."]]
// --map: the viewpoints' gain on that map instead (the map.mls of a `strata explore` run of
// indoor.sdf from the origin: the final indoor map); candidates, the decision and the layer
// need the scans' history and are left out then. --at: the viewpoints timed on that map, in
// its frame (another world's map: the campus's, say), standing on the horizontal patch nearest
// z = 0 within 3 m.

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/exploration/candidates.hpp>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/exploration/frontier_clusters.hpp>
#include <strata/exploration/information_gain.hpp>
#include <strata/exploration/scan_rays.hpp>
#include <strata/exploration/travel_costs.hpp>
#include <strata/exploration/viewpoint_selector.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/raycast.hpp>
#include <strata/mapping/raycast_grid.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/world.hpp>
#include <string>
#include <thread>
#include <vector>

#include "bench_flags.hpp"
#include "bench_timer.hpp"

namespace {

using namespace strata;
using bench::time_it;
using bench::Timing;

// Where the map's scans are taken: the foyer, along the corridor, three of the four rooms (room D,
// south-east, stays unseen, so frontiers remain). The last one is held back to time the layer's
// update from its delta.
const double kScanSites[][2] = {{0.0, 0.0},  {-3.0, -1.5}, {3.0, 0.0}, {6.0, 0.0},  {9.0, 0.0},
                                {12.0, 0.0}, {15.0, 0.0},  {4.5, 4.5}, {12.5, 4.5}, {4.5, -4.5}};

struct Site {
  const char* name;
  double x, y, yaw;
};
// Viewpoints timed: in the corridor, in the foyer, in room A.
const Site kViewpoints[] = {{"corridor (9, 0)", 9.0, 0.0, 0.0},
                            {"foyer (-1, 1)", -1.0, 1.0, 0.0},
                            {"room A (6, 5)", 6.0, 5.0, 1.0}};

Eigen::Isometry3d on_floor(const robot::RobotModel& model, double x, double y) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << x, y, -model.ground_z();
  return T;
}

mapping::PatchRef floor_patch(const mapping::MlsMap& map, double x, double y,
                              float tolerance = 0.5f) {
  const mapping::CellIndex c = map.cell_at(x, y);
  const auto level = mapping::closest_level(map.patches(c), 0.0f, tolerance);
  if (!level)
    throw std::runtime_error("no floor patch at (" + std::to_string(x) + ", " + std::to_string(y) +
                             ")");
  return {c, *level};
}

}  // namespace

int main(int argc, char** argv) {
  const strata::bench::Flags flags(
      argc, argv,
      {{"--world", std::string(STRATA_SOURCE_DIR) + "/data/worlds/indoor.sdf"},
       {"--robot", std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf"},
       {"--repeat", "20"},
       {"--json", "exploration_bench.json"},
       {"--map", ""},
       {"--at", ""}});
  if (!flags.ok()) {
    std::cerr << flags.usage("exploration_bench") << "\n";
    return 2;
  }
  const std::string world_path = flags.text("--world"), robot_path = flags.text("--robot");
  const std::string json_path = flags.text("--json"), map_path = flags.text("--map");
  // --at "x,y,yaw;...": the viewpoints named by their place; kept alive for the Site names.
  std::vector<std::string> at_names;
  std::vector<Site> sites_at;
  for (std::size_t from = 0; !flags.text("--at").empty() && from != std::string::npos;) {
    const std::string& at = flags.text("--at");
    const std::size_t end = at.find(';', from);
    const std::string one = at.substr(from, end == std::string::npos ? end : end - from);
    Site s{nullptr, 0.0, 0.0, 0.0};
    if (std::sscanf(one.c_str(), "%lf,%lf,%lf", &s.x, &s.y, &s.yaw) != 3 || map_path.empty()) {
      std::cerr << "exploration_bench: --at needs --map and places x,y,yaw, got '" << one << "'\n";
      return 2;
    }
    at_names.push_back("(" + one + ")");
    sites_at.push_back(s);
    from = end == std::string::npos ? end : end + 1;
  }
  for (std::size_t i = 0; i < sites_at.size(); ++i) sites_at[i].name = at_names[i].c_str();
  const int repeat = std::max(1, flags.integer("--repeat"));
  try {
    const sim::RayCaster caster(sim::load_world(world_path));
    const robot::RobotModel model = robot::load_robot_model(robot_path);
    const auto lines = robot::scan_lines(robot::scan_pattern_for(model.laser()), model);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());

    // The map and its layers, scan by scan; the last scan's delta is kept for the update timing.
    mapping::MlsMap map;
    exploration::ExplorationLayer layer;
    mapping::TraversabilityMap traversability = mapping::compute_traversability(map);
    const std::size_t sites = sizeof kScanSites / sizeof kScanSites[0];
    exploration::ExplorationLayer layer_before;
    mapping::MapDelta last_delta;
    for (std::size_t i = 0; i < sites && map_path.empty(); ++i) {
      sim::LidarParams lp;
      lp.seed = i + 1;
      const data::Scan scan = sim::simulate_scan(
          caster, model, lines, on_floor(model, kScanSites[i][0], kScanSites[i][1]), lp);
      if (i + 1 == sites) layer_before = layer;
      const mapping::InsertStats st = mapping::insert_scan(map, scan);
      if (i + 1 == sites) last_delta = st.delta;
      layer.update(map, st.delta);
      mapping::update_traversability(traversability, map, st.delta);
    }

    if (!map_path.empty()) map = mapping::load_map(map_path);

    nlohmann::json report;
    report["world"] = world_path;
    report["robot"] = robot_path;
    if (map_path.empty()) {
      report["scans"] = sites;
    } else {
      report["map"] = map_path;
    }
    report["patches"] = map.patch_count();
    report["cores"] = cores;
    report["repeat"] = repeat;
    const std::string what =
        map_path.empty() ? "map of " + std::to_string(sites) + " scans" : "map " + map_path;
    std::printf("strata exploration benchmark: %s, %s, %zu patches; %u cores; best of %d\n\n",
                world_path.c_str(), what.c_str(), map.patch_count(), cores, repeat);

    // 1. Information gain of one viewpoint, full pattern, on all cores; mapping::raycast on one
    //    core over the same rays for comparison.
    exploration::GainEvaluator gain(exploration::scan_rays(model));
    const exploration::ScanRays& rays = gain.rays();
    mapping::RaycastGrid grid(map);
    const Timing t_grid = time_it(
        repeat, [] {}, [&] { grid = mapping::RaycastGrid(map); });
    report["raycast_grid_build_s"] = t_grid.best_s;
    std::printf("%-18s %10s %8s %10s %9s %9s %9s %12s\n", "viewpoint", "gain", "hits", "unknown",
                "best", "median", "cpu", "raycast, 1c");
    std::printf("%-18s %10s %8s %10s %9s %9s %9s %12s\n", "", "[nat]", "", "[cells]", "[ms]",
                "[ms]", "[ms]", "[ms]");
    double worst_best = 0.0;
    const std::vector<Site> viewpoints =
        sites_at.empty() ? std::vector<Site>(std::begin(kViewpoints), std::end(kViewpoints))
                         : sites_at;
    for (const Site& s : viewpoints) {
      const float tolerance = sites_at.empty() ? 0.5f : 3.0f;
      const auto T =
          exploration::standing_pose(map, floor_patch(map, s.x, s.y, tolerance), s.yaw, model);
      exploration::GainResult g;
      const std::clock_t c0 = std::clock();
      const Timing t = time_it(
          repeat, [] {}, [&] { g = gain.evaluate(grid, *T); });
      // Processor time of both threads per evaluation: what the evaluation costs, whatever else
      // runs on the machine (wall time on a shared machine depends on it).
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / repeat;
      std::size_t ref_hits = 0;
      const Timing t_ref = time_it(
          std::max(1, repeat / 5), [] {},
          [&] {
            ref_hits = 0;
            for (std::size_t i = 0; i < rays.size(); ++i) {
              ref_hits += mapping::raycast(map, *T * rays.origin[i].cast<double>(),
                                           T->linear() * rays.direction[i].cast<double>())
                              .hit.has_value();
            }
          });
      worst_best = std::max(worst_best, t.best_s);
      report["viewpoints"].push_back({{"name", s.name},
                                      {"gain_nat", g.gain},
                                      {"patch_gain_nat", g.patch_gain},
                                      {"hits", g.hits},
                                      {"patches_hit", g.patches},
                                      {"unknown_cells", g.unknown_cells},
                                      {"best_s", t.best_s},
                                      {"median_s", t.median_s},
                                      {"rays_per_s", static_cast<double>(rays.size()) / t.best_s},
                                      {"cpu_s", cpu},
                                      {"raycast_one_core_s", t_ref.best_s}});
      std::printf("%-18s %10.1f %8zu %10zu %9.2f %9.2f %9.2f %12.2f\n", s.name, g.gain, g.hits,
                  g.unknown_cells, t.best_s * 1e3, t.median_s * 1e3, cpu * 1e3, t_ref.best_s * 1e3);
    }
    report["rays"] = rays.size();
    report["viewpoint_worst_best_s"] = worst_best;
    report["viewpoint_target_s"] = 0.005;
    report["viewpoint_meets_target"] = worst_best <= 0.005;
    std::printf(
        "\none viewpoint, %zu rays: worst best-of-%d %.2f ms (target <= 5 ms: %s); grid built in "
        "%.2f ms\n\n",
        rays.size(), repeat, worst_best * 1e3, worst_best <= 0.005 ? "met" : "NOT met",
        t_grid.best_s * 1e3);

    if (!map_path.empty()) {
      data::write_file_atomically(json_path, report.dump(2) + "\n");
      std::printf("wrote %s\n", json_path.c_str());
      return 0;
    }

    // 2. Candidates and one whole decision, the robot at the last scan site.
    const Eigen::Isometry3d robot_pose =
        on_floor(model, kScanSites[sites - 1][0], kScanSites[sites - 1][1]);
    const Eigen::Vector3d ground = robot_pose * Eigen::Vector3d(0, 0, model.ground_z());
    exploration::FrontierClusters clusters;
    const Timing t_clusters = time_it(
        repeat, [] {}, [&] { clusters = exploration::cluster_frontiers(map, layer); });
    std::optional<exploration::TravelCosts> costs;
    const Timing t_costs = time_it(
        std::max(1, repeat / 4), [] {},
        [&] { costs = exploration::compute_travel_costs(map, traversability, ground); });
    if (!costs) throw std::runtime_error("the robot stands on no traversable ground");
    exploration::CandidateSet candidates;
    const double sensor = exploration::sensor_height(model);
    const Timing t_cand = time_it(
        std::max(1, repeat / 4), [] {},
        [&] {
          candidates = exploration::generate_candidates(grid, layer, clusters, traversability,
                                                        *costs, sensor);
        });
    exploration::ViewpointSelector selector(model);
    exploration::Decision decision;
    const Timing t_decide = time_it(
        std::max(1, repeat / 10), [] {},
        [&] { decision = selector.decide(map, layer, traversability, robot_pose); });
    report["frontier_patches"] = layer.count(exploration::PatchState::frontier);
    report["clusters"] = clusters.clusters.size();
    report["clusters_s"] = t_clusters.best_s;
    report["travel_costs_s"] = t_costs.best_s;
    report["candidate_sources"] = candidates.stats.sources;
    report["candidate_beams"] = candidates.stats.beams;
    report["candidates"] = candidates.candidates.size();
    report["candidates_s"] = t_cand.best_s;
    report["decision"] = {{"seconds", t_decide.best_s},
                          {"evaluated", decision.evaluated.size()},
                          {"gain_s", decision.seconds.gain},
                          {"confirm_s", decision.seconds.confirm},
                          {"candidates_s", decision.seconds.candidates},
                          {"travel_s", decision.seconds.travel}};
    std::printf("frontier: %zu patches in %zu clusters (%.2f ms); travel costs %.1f ms\n",
                layer.count(exploration::PatchState::frontier), clusters.clusters.size(),
                t_clusters.best_s * 1e3, t_costs.best_s * 1e3);
    std::printf("candidates: %zu from %zu frontier patches, %zu beams, in %.1f ms\n",
                candidates.candidates.size(), candidates.stats.sources, candidates.stats.beams,
                t_cand.best_s * 1e3);
    std::printf(
        "one decision (%zu candidates evaluated): %.1f ms, of which gain %.1f ms, confirming the "
        "sample %.1f ms\n\n",
        decision.evaluated.size(), t_decide.best_s * 1e3, decision.seconds.gain * 1e3,
        decision.seconds.confirm * 1e3);

    // 3. The layer after the last scan: from its delta, and recomputed in full.
    exploration::ExplorationLayer updated;
    const Timing t_update = time_it(
        repeat, [&] { updated = layer_before; }, [&] { updated.update(map, last_delta); });
    exploration::ExplorationLayer full;
    const Timing t_full = time_it(
        repeat, [&] { full = layer_before; }, [&] { full.recompute(map); });
    report["layer_update"] = {{"delta_cells", last_delta.size()},
                              {"update_s", t_update.best_s},
                              {"recompute_s", t_full.best_s},
                              {"equal", updated == layer}};
    std::printf(
        "layer: update from a scan's delta (%zu cells) %.2f ms, full recomputation %.2f ms (%zu "
        "patches)\n",
        last_delta.size(), t_update.best_s * 1e3, t_full.best_s * 1e3, layer.size());

    data::write_file_atomically(json_path, report.dump(2) + "\n");
    std::printf("\nwrote %s\n", json_path.c_str());
  } catch (const std::exception& e) {
    std::cerr << "exploration_bench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
