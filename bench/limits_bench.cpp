// Limits benchmark: one synthetic scan of 10 million points inserted into an empty map, which
// gives a map of about 5 million patches, then that map saved, loaded, its traversability
// computed, a planner built on it and a path planned across it. Each phase reports its time and
// the peak resident memory it reached (VmHWM, reset before each phase), so that the largest
// inputs the issue names are shown to fit, with their cost.
// Usage: limits_bench [--points N] [--patches N] [--out FILE.mls] [--json FILE]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <strata/data/atomic_file.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/map_stats.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/locate.hpp>
#include <strata/planning/mls_planner.hpp>
#include <string>

#include "bench_flags.hpp"
#include "bench_threads.hpp"
#include "bench_timer.hpp"

namespace {

using namespace strata;

constexpr double kMiB = 1048576.0;
constexpr double kResolution = 0.1;  // the map's default cell

// Gentle terrain, traversable everywhere except on the blocks: 1 m high, 4 x 4 m, every 20 m.
double terrain(double x, double y) {
  const double ground = 0.2 * std::sin(x / 8.0) + 0.15 * std::cos(y / 6.0);
  const double bx = std::fmod(std::abs(x) + 10.0, 20.0), by = std::fmod(std::abs(y) + 10.0, 20.0);
  return ground + ((bx < 4.0 && by < 4.0) ? 1.0 : 0.0);
}

// One scan from 2 m above the centre of a square of side x side cells: `per_cell` points in each
// cell, at jittered positions on the terrain with 5 mm of noise (sensor frame).
data::Scan synthetic_scan(int side, int per_cell) {
  data::Scan scan;
  scan.T_world_sensor = Eigen::Isometry3d::Identity();
  scan.T_world_sensor.translation() = Eigen::Vector3d(0.0, 0.0, 2.0);
  scan.points.reserve(static_cast<std::size_t>(side) * side * per_cell);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.05, 0.95);
  std::normal_distribution<double> noise(0.0, 0.005);
  const int half = side / 2;  // whole cells, so that each jittered point stays in its cell
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      for (int k = 0; k < per_cell; ++k) {
        const double x = (i - half + jitter(rng)) * kResolution;
        const double y = (j - half + jitter(rng)) * kResolution;
        scan.points.emplace_back(static_cast<float>(x), static_cast<float>(y),
                                 static_cast<float>(terrain(x, y) + noise(rng) - 2.0));
      }
    }
  }
  return scan;
}

std::size_t mem_total_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  while (in >> key >> kib) {
    if (key == "MemTotal:") return kib * 1024;
    in.ignore(1 << 10, '\n');
  }
  return 0;
}

// Runs one phase: its wall time, the peak resident memory during it, the resident memory after.
struct Phases {
  nlohmann::json rows = nlohmann::json::array();
  std::size_t peak = 0;

  void run(const std::string& name, const std::function<std::string()>& body) {
    bench::reset_peak_memory();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = bench::process_cpu_seconds();
    const std::string note = body();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = bench::process_cpu_seconds() - c0;
    const std::size_t hwm = bench::peak_memory_bytes(), rss = bench::proc_status_bytes("VmRSS");
    peak = std::max(peak, hwm);
    rows.push_back({{"phase", name},
                    {"seconds", s},
                    {"cpu_per_wall", s > 0 ? cpu / s : 0.0},
                    {"peak_rss_bytes", hwm},
                    {"rss_after_bytes", rss},
                    {"note", note}});
    std::printf("%-34s %9.2f s %6.2f %10.1f MiB %10.1f MiB  %s\n", name.c_str(), s,
                s > 0 ? cpu / s : 0.0, hwm / kMiB, rss / kMiB, note.c_str());
    std::fflush(stdout);
  }
};

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string default_out =
      (std::filesystem::temp_directory_path() / "strata_limits_bench.mls").string();
  const bench::Flags flags(argc, argv,
                           {{"--points", "10000000"},
                            {"--patches", "5000000"},
                            {"--out", default_out},
                            {"--json", "limits_bench.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("limits_bench") << "\n";
    return 2;
  }
  const double points_wanted = std::max(1.0, flags.real("--points"));
  const double patches_wanted = std::max(1.0, flags.real("--patches"));
  const std::string out = flags.text("--out"), json_path = flags.text("--json");
  // One patch per cell of a square; the points spread evenly over its cells.
  const int side = static_cast<int>(std::ceil(std::sqrt(patches_wanted)));
  const int per_cell =
      std::max(1, static_cast<int>(std::lround(points_wanted / (double(side) * side))));
  const double extent = side * kResolution;

  std::printf(
      "strata limits benchmark: %d x %d cells (%.1f m square), %d points per cell; %u strata "
      "threads\n",
      side, side, extent, per_cell, bench::strata_pool_threads());
  std::printf("machine memory %.0f MiB; peak = VmHWM reset before each phase\n\n",
              mem_total_bytes() / kMiB);
  std::printf("%-34s %11s %6s %14s %14s\n", "phase", "time", "cores", "peak RSS", "RSS after");
  Phases ph;
  nlohmann::json report;
  std::optional<data::Scan> scan;
  std::optional<mapping::MlsMap> map;
  std::size_t patches = 0;
  ph.run("generate the scan", [&] {
    scan = synthetic_scan(side, per_cell);
    return fmt("%.0f points, %.1f MiB of points", static_cast<double>(scan->points.size()),
               scan->points.size() * sizeof(Eigen::Vector3f) / kMiB);
  });
  report["points"] = scan->points.size();
  ph.run("insert_scan (defaults, with delta)", [&] {
    map.emplace();
    const mapping::InsertStats st = mapping::insert_scan(*map, *scan);
    patches = map->patch_count();
    return fmt("%.0f inserted, %.0f patches, delta of %.0f cells", static_cast<double>(st.inserted),
               static_cast<double>(patches), static_cast<double>(st.delta.cells.size()));
  });
  report["patches"] = patches;
  ph.run("drop the scan", [&] {
    scan.reset();
    const auto s = mapping::compute_stats(*map);
    return fmt("map %.1f MiB, %.1f B per patch", s.memory_bytes / kMiB,
               double(s.memory_bytes) / s.patches);
  });
  ph.run("save_map", [&] {
    mapping::save_map(out, *map);
    return fmt("%.1f MiB file", std::filesystem::file_size(out) / kMiB);
  });
  ph.run("drop the map, load_map", [&] {
    map.reset();
    map = mapping::load_map(out);
    if (map->patch_count() != patches) throw std::runtime_error("the loaded map lost patches");
    return fmt("%.0f patches", static_cast<double>(map->patch_count()));
  });
  std::optional<mapping::TraversabilityMap> layer;
  ph.run("compute_traversability", [&] {
    layer = mapping::compute_traversability(*map);
    return std::string();
  });
  std::optional<planning::MlsPlanner> planner;
  ph.run("MlsPlanner (patch graph, roadmap)", [&] {
    planner.emplace(*map, *layer);
    return fmt("%.0f graph nodes, %.0f roadmap vertices",
               static_cast<double>(planner->graph().traversable_nodes),
               static_cast<double>(planner->roadmap_vertices()));
  });
  // Across the square, from near one corner to near the other, in the open lanes between the
  // blocks (|x| and |y| multiples of 20 m), never on a block's top, which is its own island.
  const double c = 20.0 * std::floor(0.42 * extent / 20.0);
  const auto from = planning::nearest_traversable(*map, *layer, -c, -c);
  const auto to = planning::nearest_traversable(*map, *layer, c, c);
  planning::PlanResult plan;
  ph.run("plan corner to corner", [&] {
    if (!from || !to) throw std::runtime_error("no traversable ground near the corners");
    plan = planner->plan(*from, *to);
    return std::string(planning::to_string(plan.status)) +
           fmt(", %.1f m, cost %.1f, %.0f waypoints", plan.length, plan.cost,
               double(plan.waypoints.size()));
  });
  std::filesystem::remove(out);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double maxrss = static_cast<double>(u.ru_maxrss) * 1024.0;
  std::printf(
      "\npeak resident memory: %.1f MiB (highest phase VmHWM), ru_maxrss %.1f MiB, of %.0f MiB\n",
      ph.peak / kMiB, maxrss / kMiB, mem_total_bytes() / kMiB);
  report["side_cells"] = side;
  report["points_per_cell"] = per_cell;
  report["phases"] = ph.rows;
  report["peak_rss_bytes"] = ph.peak;
  report["ru_maxrss_bytes"] = maxrss;
  report["mem_total_bytes"] = mem_total_bytes();
  report["plan_status"] = planning::to_string(plan.status);
  report["threads"] = {{"strata", bench::strata_pool_threads()}};
  data::write_file_atomically(json_path, report.dump(2) + "\n");
  std::printf("wrote %s\n", json_path.c_str());
  return plan.status == planning::PlanStatus::exact ? 0 : 1;
}
