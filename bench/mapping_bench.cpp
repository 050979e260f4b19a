// Mapping benchmark: MLS insertion, ray casting and memory, side by side with OctoMap at the same
// resolution on the same points and rays. Single-threaded (one core). Every side runs --repeat
// times and is compared by its median. Prints a table and writes JSON.
// Usage: mapping_bench [--data DIR] [--repeat N] [--tile-size N] [--json FILE]

#include <octomap/octomap.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_stats.hpp>
#include <strata/mapping/raycast.hpp>
#include <string>
#include <vector>

#include "bench_flags.hpp"
#include "bench_threads.hpp"
#include "bench_timer.hpp"

namespace {

using namespace strata;
using bench::time_it;
using bench::Timing;

constexpr double kResolution = 0.1;

struct PointSet {
  std::string name;
  std::vector<data::Scan> scans;  // range-filtered, sensor frame, with poses
  std::size_t points = 0;
};

// Points inside the data set's own range limits, so that both maps get exactly the same input.
data::Scan range_filtered(const data::Scan& s, double lo, double hi) {
  data::Scan out;
  out.T_world_sensor = s.T_world_sensor;
  for (const auto& p : s.points) {
    const double r = p.norm();
    if (p.allFinite() && r >= lo && r < hi) out.points.push_back(p);
  }
  return out;
}

octomap::Pointcloud world_cloud(const data::Scan& s) {
  octomap::Pointcloud pc;
  pc.reserve(s.points.size());
  for (const auto& p : s.points) {
    const Eigen::Vector3d w = s.T_world_sensor * p.cast<double>();
    pc.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
  }
  return pc;
}

octomap::point3d origin_of(const data::Scan& s) {
  const Eigen::Vector3d o = s.T_world_sensor.translation();
  return {static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z())};
}

int g_tile_size = mapping::MlsParams{}.tile_size;

mapping::MlsMap build_mls(const PointSet& set) {
  mapping::MlsParams mp;
  mp.tile_size = g_tile_size;
  mapping::MlsMap map(mp);
  mapping::InsertParams ip;
  ip.record_delta = false;
  for (const auto& s : set.scans) mapping::insert_scan(map, s, ip);
  return map;
}

// One side's figures: median and best time, the rate at the median, the cores it kept busy.
nlohmann::json side(const Timing& t, double items) {
  return {{"median_s", t.median_s},
          {"best_s", t.best_s},
          {"per_s", items / t.median_s},
          {"cpu_per_wall", t.cpu_per_wall},
          {"cpu_median_s", t.cpu_median_s}};
}

// Every side runs `repeat` times and is compared by its median.
nlohmann::json bench_insertion(const PointSet& set, int repeat) {
  std::vector<octomap::Pointcloud> clouds;
  for (const auto& s : set.scans) clouds.push_back(world_cloud(s));
  mapping::MlsMap mls;
  const Timing ours = time_it(
      repeat, [&] { mls = mapping::MlsMap{}; }, [&] { mls = build_mls(set); });
  std::unique_ptr<octomap::OcTree> tree;
  const Timing oct_full = time_it(
      repeat, [&] { tree = std::make_unique<octomap::OcTree>(kResolution); },
      [&] {
        for (std::size_t i = 0; i < clouds.size(); ++i) {
          tree->insertPointCloud(clouds[i],
                                 origin_of(set.scans[i]));  // points are range-filtered already
        }
      });
  const Timing oct_end = time_it(
      repeat, [&] { tree = std::make_unique<octomap::OcTree>(kResolution); },
      [&] {
        for (const auto& pc : clouds) {
          for (const auto& p : pc) tree->updateNode(p, true);
        }
      });
  const double n = static_cast<double>(set.points);
  return {{"name", set.name},
          {"points", set.points},
          {"strata", side(ours, n)},
          {"octomap_insertPointCloud", side(oct_full, n)},
          {"octomap_updateNode", side(oct_end, n)},
          {"ratio_vs_insertPointCloud", oct_full.median_s / ours.median_s},
          {"ratio_vs_updateNode", oct_end.median_s / ours.median_s},
          {"cpu_ratio_vs_insertPointCloud", oct_full.cpu_median_s / ours.cpu_median_s},
          {"cpu_ratio_vs_updateNode", oct_end.cpu_median_s / ours.cpu_median_s}};
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(argc, argv,
                           {{"--data", strata::bench::default_data_dir()},
                            {"--repeat", "7"},
                            {"--tile-size", std::to_string(mapping::MlsParams{}.tile_size)},
                            {"--json", "mapping_bench.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("mapping_bench") << "\n";
    return 2;
  }
  const std::string data_dir = flags.text("--data"), json_path = flags.text("--json");
  const int repeat = std::max(1, flags.integer("--repeat"));
  g_tile_size = flags.integer("--tile-size");

  // The two point sets: the real 3DTK scans and one synthetic tilting-laser scan of 58,644 rays.
  const data::TiltScanPattern pattern;
  const auto directions = data::tilt_scan_directions(pattern);
  PointSet synthetic{"synthetic tilting-laser scan (analytic room)", {}, 0};
  {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);
    synthetic.scans.push_back(
        data::simulate_scan(data::demo_room_scene(), pose, directions, pattern.max_range, 0.01, 7));
    synthetic.points = synthetic.scans[0].points.size();
  }
  const std::string tdtk = data_dir + "/3dtk_dat_three_scans";
  const bool have_3dtk = std::filesystem::is_directory(tdtk);
  PointSet real{"3DTK three scans (range 0.48-32.76 m)", {}, 0};
  if (have_3dtk) {
    for (int i : data::list_3dtk_scans(tdtk)) {
      real.scans.push_back(range_filtered(data::read_3dtk_scan(tdtk, i), data::kThreeDtkMinRange,
                                          data::kThreeDtkMaxRange));
      real.points += real.scans.back().points.size();
    }
  } else {
    std::cerr << "mapping_bench: no 3DTK scans at " << tdtk
              << "; the ray casting and memory figures use the synthetic scan instead\n";
  }

  nlohmann::json report;
  report["resolution_m"] = kResolution;
  report["repeat"] = repeat;
  report["tile_size"] = g_tile_size;
  report["insertion"] = nlohmann::json::array();
  if (have_3dtk) report["insertion"].push_back(bench_insertion(real, repeat));
  report["insertion"].push_back(bench_insertion(synthetic, repeat));

  // Ray casting: the full pattern from the first scan's origin into the map of all scans.
  const PointSet& cast_set = have_3dtk ? real : synthetic;
  mapping::MlsMap mls = build_mls(cast_set);
  mls.shrink_to_fit();  // as `strata map build` leaves it
  octomap::OcTree tree(kResolution);
  for (const auto& s : cast_set.scans) tree.insertPointCloud(world_cloud(s), origin_of(s));
  const Eigen::Isometry3d& T0 = cast_set.scans[0].T_world_sensor;
  std::vector<Eigen::Vector3d> world_dirs;
  for (const auto& d : directions) world_dirs.push_back(T0.linear() * d.cast<double>());
  const Eigen::Vector3d o = T0.translation();
  const octomap::point3d oo = origin_of(cast_set.scans[0]);

  mapping::RaycastParams hit_only{pattern.max_range, 0.05, false};
  mapping::RaycastParams with_unknown{pattern.max_range, 0.05, true};
  std::size_t ours_hits = 0, cells = 0, unknown = 0, cells_u = 0;
  std::vector<double> ours_range(world_dirs.size(), -1.0);
  const Timing t_hit = time_it(
      repeat, [&] { ours_hits = cells = 0; },
      [&] {
        for (std::size_t i = 0; i < world_dirs.size(); ++i) {
          const auto r = mapping::raycast(mls, o, world_dirs[i], hit_only);
          cells += r.cells_visited;
          if (r.hit) {
            ++ours_hits;
            ours_range[i] = r.hit->distance;
          }
        }
      });
  const Timing t_unknown = time_it(
      repeat, [&] { unknown = cells_u = 0; },
      [&] {
        for (const auto& d : world_dirs) {
          const auto r = mapping::raycast(mls, o, d, with_unknown);
          unknown += r.unknown_cells;
          cells_u += r.cells_visited;
        }
      });
  std::size_t oct_hits = 0, both = 0, agree = 0;
  const Timing t_oct = time_it(
      repeat, [&] { oct_hits = both = agree = 0; },
      [&] {
        for (std::size_t i = 0; i < world_dirs.size(); ++i) {
          const auto& d = world_dirs[i];
          octomap::point3d end;
          const bool hit =
              tree.castRay(oo,
                           octomap::point3d(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                            static_cast<float>(d.z())),
                           end, true, pattern.max_range);
          if (!hit) continue;
          ++oct_hits;
          if (ours_range[i] >= 0) {
            ++both;
            agree += std::abs((end - oo).norm() - ours_range[i]) < 0.3;
          }
        }
      });
  const double rays = static_cast<double>(world_dirs.size());
  report["raycast"] = {
      {"map", cast_set.name},
      {"rays", world_dirs.size()},
      {"strata", side(t_hit, rays)},
      {"strata_cells_per_s", static_cast<double>(cells) / t_hit.median_s},
      {"strata_hits", ours_hits},
      {"strata_with_unknown", side(t_unknown, rays)},
      {"strata_with_unknown_cells_per_s", static_cast<double>(cells_u) / t_unknown.median_s},
      {"strata_unknown_cells", unknown},
      {"octomap", side(t_oct, rays)},
      {"octomap_hits", oct_hits},
      {"hits_by_both", both},
      {"hits_by_both_within_0.3m", agree},
      {"ratio_hit_only", t_oct.median_s / t_hit.median_s},
      {"ratio_with_unknown", t_oct.median_s / t_unknown.median_s},
      {"cpu_ratio_hit_only", t_oct.cpu_median_s / t_hit.cpu_median_s},
      {"cpu_ratio_with_unknown", t_oct.cpu_median_s / t_unknown.cpu_median_s}};

  const auto stats = mapping::compute_stats(mls);
  report["memory"] = {
      {"map", cast_set.name},
      {"strata_patches", stats.patches},
      {"strata_bytes", stats.memory_bytes},
      {"strata_bytes_per_patch_record", sizeof(mapping::Patch)},
      {"strata_bytes_per_patch_in_map", static_cast<double>(stats.memory_bytes) / stats.patches},
      {"octomap_nodes", tree.size()},
      {"octomap_bytes", tree.memoryUsage()},
      {"ratio_bytes", static_cast<double>(tree.memoryUsage()) / stats.memory_bytes}};

  // Neither side starts threads here: strata's insertion and ray casting are serial, and
  // Debian's OctoMap is built without OpenMP; "cores busy" (CPU / wall time) shows what ran.
  report["threads"] = {
      {"strata", 1},
      {"octomap", bench::openmp_max_threads() < 0 ? 1 : bench::openmp_max_threads()},
      {"openmp", bench::openmp_text()}};
  std::printf(
      "strata mapping benchmark (resolution %.2f m, tile %d cells, median of %d runs per side)\n",
      kResolution, g_tile_size, repeat);
  std::printf("threads: strata 1 (serial insertion and ray casting), OctoMap 1 (%s)\n\n",
              bench::openmp_text().c_str());
  auto rate = [](const nlohmann::json& j) { return j["per_s"].get<double>() * 1e-6; };
  auto busy = [](const nlohmann::json& j) { return j["cpu_per_wall"].get<double>(); };
  std::printf("%-48s %14s %14s %14s\n", "insertion [M points/s, median]", "strata", "oct.insertPC",
              "oct.updateNode");
  for (const auto& r : report["insertion"]) {
    std::printf("%-48s %14.2f %14.3f %14.3f\n", r["name"].get<std::string>().c_str(),
                rate(r["strata"]), rate(r["octomap_insertPointCloud"]),
                rate(r["octomap_updateNode"]));
    std::printf("%-48s %14s %13.1fx %13.1fx\n", "  ratio strata / OctoMap", "",
                r["ratio_vs_insertPointCloud"].get<double>(),
                r["ratio_vs_updateNode"].get<double>());
    std::printf("%-48s %14s %13.1fx %13.1fx\n", "  ratio by median CPU time", "",
                r["cpu_ratio_vs_insertPointCloud"].get<double>(),
                r["cpu_ratio_vs_updateNode"].get<double>());
    std::printf("%-48s %14.2f %14.2f %14.2f\n", "  cores busy (CPU / wall)", busy(r["strata"]),
                busy(r["octomap_insertPointCloud"]), busy(r["octomap_updateNode"]));
  }
  const auto& rc = report["raycast"];
  std::printf("\nray casting, %zu-ray pattern from scan 0 into: %s (median)\n", world_dirs.size(),
              cast_set.name.c_str());
  std::printf(
      "  strata first hit      %8.2f M rays/s %8.1f M cells/s  (%.1fx OctoMap)  cores busy %.2f\n",
      rate(rc["strata"]), rc["strata_cells_per_s"].get<double>() * 1e-6,
      rc["ratio_hit_only"].get<double>(), busy(rc["strata"]));
  std::printf(
      "  strata + unknown      %8.2f M rays/s %8.1f M cells/s  (%.1fx OctoMap)  cores busy %.2f\n",
      rate(rc["strata_with_unknown"]), rc["strata_with_unknown_cells_per_s"].get<double>() * 1e-6,
      rc["ratio_with_unknown"].get<double>(), busy(rc["strata_with_unknown"]));
  std::printf("  OctoMap castRay       %8.3f M rays/s %26s cores busy %.2f\n", rate(rc["octomap"]),
              "", busy(rc["octomap"]));
  std::printf("  ratios by median CPU time: %.1fx first hit, %.1fx with unknown\n",
              rc["cpu_ratio_hit_only"].get<double>(), rc["cpu_ratio_with_unknown"].get<double>());
  std::printf("  hits: strata %zu, OctoMap %zu, both %zu (of which within 0.3 m: %zu)\n", ours_hits,
              oct_hits, both, agree);
  const auto& m = report["memory"];
  std::printf(
      "\nmemory: strata %.2f MiB for %zu patches (%.1f B/patch in the map, %zu B/patch record); "
      "OctoMap %.2f MiB for %zu nodes (%.1fx strata)\n",
      stats.memory_bytes / 1048576.0, stats.patches,
      m["strata_bytes_per_patch_in_map"].get<double>(), sizeof(mapping::Patch),
      tree.memoryUsage() / 1048576.0, tree.size(), m["ratio_bytes"].get<double>());
  data::write_file_atomically(json_path, report.dump(2) + "\n");
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
