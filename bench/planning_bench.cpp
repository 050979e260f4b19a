// Planning benchmark on a map of about 200,000 patches: full and incremental traversability,
// Dijkstra to all patches, OMPL roadmap construction and queries against the Dijkstra optimum.
// Usage: planning_bench [--map FILE.mls] [--repeat N] [--roadmap-seconds S] [--json FILE]
// Without --map it builds a synthetic 450 x 450-cell terrain (hills, obstacles, a bridge).

#include <strata/data/atomic_file.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/dijkstra.hpp>
#include <strata/planning/locate.hpp>
#include <strata/planning/mls_planner.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <thread>

#include "bench_flags.hpp"
#include "bench_timer.hpp"

namespace {

using namespace strata;

mapping::Patch patch_at(float z) {
  mapping::Patch p;
  p.mean = z;
  p.variance = 1e-4f;
  p.count = 10;
  return p;
}

// Gentle hills, a grid of box obstacles and a bridge: 450 x 450 cells of 0.1 m, multi-level
// under the bridge deck.
mapping::MlsMap synthetic_terrain() {
  mapping::MlsMap map;
  for (int x = 0; x < 450; ++x) {
    for (int y = 0; y < 450; ++y) {
      const double wx = x * 0.1, wy = y * 0.1;
      const float ground = static_cast<float>(0.4 * std::sin(wx / 6.0) * std::cos(wy / 7.0));
      std::vector<mapping::Patch> cell{patch_at(ground)};
      const bool box = (x % 60 >= 20 && x % 60 < 28) && (y % 60 >= 30 && y % 60 < 38);
      if (box) {
        cell[0].depth = 1.0f;
        cell[0].mean = ground + 1.0f;
        cell[0].set_vertical(true);
      }
      if (y >= 200 && y < 220 && x >= 100 && x < 300) cell.push_back(patch_at(ground + 2.5f));
      map.set_patches({x, y}, cell.data(), static_cast<int>(cell.size()));
    }
  }
  return map;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(argc, argv,
                           {{"--map", ""}, {"--repeat", "5"}, {"--roadmap-seconds", "0.5"}, {"--json", "planning_bench.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("planning_bench") << "\n";
    return 2;
  }
  const std::string map_path = flags.text("--map"), json_path = flags.text("--json");
  const int repeat = std::max(1, flags.integer("--repeat"));
  const double roadmap_seconds = flags.real("--roadmap-seconds");
  mapping::MlsMap map = map_path.empty() ? synthetic_terrain() : mapping::load_map(map_path);
  const std::string map_name = map_path.empty() ? "synthetic 45 x 45 m terrain" : map_path;
  const std::size_t patches = map.patch_count();

  // Full traversability.
  mapping::TraversabilityMap layer;
  const bench::Timing full = bench::time_it(repeat, [] {}, [&] { layer = mapping::compute_traversability(map); });

  // Incremental update after "one scan": every cell within 5 m of a point is rewritten.
  std::vector<mapping::CellIndex> touched;
  const mapping::CellIndex centre = map.cell_at(map_path.empty() ? 15.0 : 0.0, map_path.empty() ? 15.0 : 0.0);
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange) {
    if (std::hypot(c.x - centre.x, c.y - centre.y) * map.resolution() <= 5.0) touched.push_back(c);
  });
  for (const mapping::CellIndex c : touched) {
    std::vector<mapping::Patch> cell(map.patches(c).begin(), map.patches(c).end());
    cell[0].variance *= 0.5f;  // a new measurement: same surfaces, less uncertain
    map.set_patches(c, cell.data(), static_cast<int>(cell.size()));
  }
  mapping::TraversabilityMap updated = layer;
  const bench::Timing incremental = bench::time_it(
      repeat, [&] { updated = layer; }, [&] { mapping::update_traversability(updated, map, touched); });
  layer = updated;

  // Dijkstra to all patches.
  planning::PatchGraph graph;
  const bench::Timing graph_time = bench::time_it(repeat, [] {}, [&] { graph = planning::build_patch_graph(map, layer); });
  std::vector<std::uint32_t> traversable;
  for (std::uint32_t i = 0; i < graph.nodes(); ++i) {
    if (graph.traversability[i] > 0.0f) traversable.push_back(i);
  }
  if (traversable.empty()) {
    std::cerr << "planning_bench: the map has no traversable patch\n";
    return 1;
  }
  std::mt19937 rng(7);
  const std::uint32_t source = traversable[traversable.size() / 2];
  planning::DijkstraResult dj;
  const bench::Timing dijkstra = bench::time_it(repeat, [] {}, [&] { dj = planning::dijkstra(graph, source); });

  // OMPL: roadmap construction, then queries between random reachable patches.
  planning::PlannerParams params;
  params.time_limit = 2.0;
  params.exact_reference = false;  // the query alone is timed; its optimum is computed below
  planning::MlsPlanner planner(map, layer, params);
  const double t0 = now_s();
  planner.build_roadmap(roadmap_seconds);
  const double roadmap_s = now_s() - t0;
  const std::size_t vertices = planner.roadmap_vertices();
  std::vector<double> query_s, ratio;
  int exact = 0, queries = 0;
  std::uniform_int_distribution<std::size_t> pick(0, traversable.size() - 1);
  const Eigen::Vector3f s3 = graph.centre[source];
  while (queries < 20) {
    const std::uint32_t goal = traversable[pick(rng)];
    if (!dj.reachable(goal)) continue;
    const Eigen::Vector3f g3 = graph.centre[goal];
    if ((g3 - s3).head<2>().norm() < 10.0f) continue;  // long queries only
    ++queries;
    const planning::PlanResult r = planner.plan(s3.cast<double>(), g3.cast<double>());
    query_s.push_back(r.seconds);
    if (r.status == planning::PlanStatus::exact) {
      ++exact;
      ratio.push_back(r.cost / planning::astar(graph, source, goal).cost);
    }
  }
  std::sort(query_s.begin(), query_s.end());
  std::sort(ratio.begin(), ratio.end());
  const double q_median = query_s[query_s.size() / 2];
  const double r_median = ratio.empty() ? NAN : ratio[ratio.size() / 2];
  const double r_max = ratio.empty() ? NAN : ratio.back();

  nlohmann::json j = {{"map", map_name},
                      {"patches", patches},
                      {"threads", std::thread::hardware_concurrency()},
                      {"traversability_full_ms", full.best_s * 1e3},
                      {"traversability_incremental_ms", incremental.best_s * 1e3},
                      {"incremental_touched_cells", touched.size()},
                      {"graph_build_ms", graph_time.best_s * 1e3},
                      {"dijkstra_all_ms", dijkstra.best_s * 1e3},
                      {"roadmap_build_s", roadmap_s},
                      {"roadmap_vertices", vertices},
                      {"queries", queries},
                      {"queries_exact", exact},
                      {"query_median_ms", q_median * 1e3},
                      {"query_max_ms", query_s.back() * 1e3},
                      {"cost_ratio_median", r_median},
                      {"cost_ratio_max", r_max}};
  std::printf("strata planning benchmark on %s: %zu patches, %u threads, best of %d\n\n", map_name.c_str(),
              patches, std::thread::hardware_concurrency(), repeat);
  std::printf("%-46s %10s %10s\n", "step", "measured", "target");
  std::printf("%-46s %8.1f ms %7s ms\n", "traversability, full", full.best_s * 1e3, "<= 50");
  std::printf("%-46s %8.1f ms\n", ("traversability, incremental (" + std::to_string(touched.size()) + " cells)").c_str(),
              incremental.best_s * 1e3);
  std::printf("%-46s %8.1f ms\n", "patch graph", graph_time.best_s * 1e3);
  std::printf("%-46s %8.1f ms %7s ms\n", "Dijkstra to all patches", dijkstra.best_s * 1e3, "<= 50");
  std::printf("%-46s %8.2f s  (%zu vertices)\n", "LazyPRM* roadmap construction", roadmap_s, vertices);
  std::printf("%-46s %8.1f ms %7s ms  (max %.1f ms)\n", "query on the roadmap, median of 20", q_median * 1e3,
              "<= 20", query_s.back() * 1e3);
  std::printf("%-46s %9.3f  %9s   (max %.3f; %d of %d exact)\n", "OMPL cost / Dijkstra cost, median", r_median,
              "<= 1.10", r_max, exact, queries);
  data::write_file_atomically(json_path, j.dump(2) + "\n");
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
