// Planning benchmark (issue 10, and the planner's share of issue 8), on the campus ground truth
// and on a synthetic map of about 200,000 patches, side by side: traversability, the patch graph
// built in full and updated from one scan's delta, Dijkstra to all patches, the roadmap, OMPL
// queries between random pairs on the kept roadmap against the exact optimum (A*, computed after
// each query and never inside it), a 2 x 2 m change, and a replan after a change of 5 % of the
// cells.
// Usage: planning_bench [--map FILE.mls] [--maps both|campus|synthetic] [--repeat N]
//                       [--queries N] [--roadmap-neighbours K] [--json FILE]
// Without --map the campus ground truth is computed from data/worlds/campus.sdf.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <strata/data/atomic_file.hpp>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/planning/dijkstra.hpp>
#include <strata/planning/mls_planner.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/ray_caster.hpp>
#include <strata/sim/world.hpp>
#include <string>
#include <thread>

#include "bench_flags.hpp"
#include "bench_timer.hpp"
#include "planning_bench_maps.hpp"

namespace {

using namespace strata;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(
      v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1));
  return v[q <= 0.0 ? 0 : k];
}

// A traversable node whose footprint has room to turn, drawn at random.
std::uint32_t draw_node(const planning::PatchGraph& g, std::mt19937& rng) {
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(g.nodes() - 1));
  for (;;) {
    const std::uint32_t id = pick(rng);
    if (g.traversable(id) && g.traversability[id] > 0.5f) return id;
  }
}

nlohmann::json run(mapping::MlsMap map, const std::string& name, int repeat, int queries,
                   const planning::PlannerParams& params) {
  nlohmann::json j = {{"map", name}, {"patches", map.patch_count()}};
  const mapping::TraversabilityParams tp;
  mapping::TraversabilityMap layer;
  j["traversability_full_ms"] =
      bench::time_it(
          repeat, [] {}, [&] { layer = mapping::compute_traversability(map, tp); })
          .best_s *
      1e3;
  planning::PatchGraph graph;
  const double graph_full =
      bench::time_it(
          repeat, [] {}, [&] { graph = planning::build_patch_graph(map, layer); })
          .best_s;
  j["graph_full_ms"] = graph_full * 1e3;
  j["traversable_patches"] = graph.traversable_nodes;

  std::mt19937 rng(7);
  // Dijkstra from a patch near the middle of the traversable ground.
  Eigen::Vector3f mid = Eigen::Vector3f::Zero();
  for (std::uint32_t i = 0; i < graph.nodes(); ++i) {
    if (graph.traversable(i)) mid += graph.centre[i] / static_cast<float>(graph.traversable_nodes);
  }
  std::uint32_t source = draw_node(graph, rng);
  for (int k = 0; k < 2000; ++k) {
    const std::uint32_t c = draw_node(graph, rng);
    if ((graph.centre[c] - mid).head<2>().norm() < (graph.centre[source] - mid).head<2>().norm())
      source = c;
  }
  planning::DijkstraResult dj;
  j["dijkstra_all_ms"] = bench::time_it(
                             repeat, [] {}, [&] { dj = planning::dijkstra(graph, source); })
                             .best_s *
                         1e3;
  j["dijkstra_settled"] = dj.settled;
  planning::TravelCosts tc;
  j["travel_costs_ms"] =
      bench::time_it(
          repeat, [] {}, [&] { tc = planning::travel_costs(graph, graph.ref(source)); })
          .best_s *
      1e3;

  // The planner: graph plus roadmap grown to its density.
  auto t0 = std::chrono::steady_clock::now();
  planning::MlsPlanner planner(map, layer, params);
  j["planner_build_s"] = seconds_since(t0);
  j["roadmap_vertices"] = planner.roadmap_vertices();

  // Queries between random pairs at least 10 m apart in one component, on the kept roadmap.
  std::vector<double> query_ms, ratio;
  int exact = 0, other = 0, invalid = 0;
  while (static_cast<int>(query_ms.size()) < queries) {
    const std::uint32_t a = draw_node(graph, rng), b = draw_node(graph, rng);
    if (graph.component(a) != graph.component(b) ||
        (graph.centre[a] - graph.centre[b]).head<2>().norm() < 10.0f)
      continue;
    const planning::PlanResult r =
        planner.plan(graph.centre[a].cast<double>(), graph.centre[b].cast<double>());
    if (r.status == planning::PlanStatus::invalid_start ||
        r.status == planning::PlanStatus::invalid_goal) {
      ++invalid;  // the footprint does not fit there: not a query
      continue;
    }
    query_ms.push_back(r.seconds * 1e3);
    if (r.status != planning::PlanStatus::exact) {
      ++other;
      j["queries_not_exact_said"].push_back(std::string(planning::to_string(r.status)) + ": " +
                                            r.message);
      continue;
    }
    ++exact;
    ratio.push_back(r.cost / planning::astar(graph, a, b).cost);  // the reference, after the query
  }
  j["queries"] = query_ms.size();
  j["queries_exact"] = exact;
  j["queries_not_exact"] = other;
  j["pairs_redrawn_footprint"] = invalid;
  j["query_median_ms"] = quantile(query_ms, 0.5);
  j["query_p95_ms"] = quantile(query_ms, 0.95);
  j["query_max_ms"] = quantile(query_ms, 1.0);
  j["cost_ratio_median"] = quantile(ratio, 0.5);
  j["cost_ratio_max"] = quantile(ratio, 1.0);

  // One scan at the source: the delta updates of traversability, the graph and the planner.
  const Eigen::Vector3d sensor = graph.centre[source].cast<double>() + Eigen::Vector3d(0, 0, 0.6);
  const mapping::InsertStats scan = mapping::insert_scan(map, bench::scan_of_map(map, sensor, 1));
  j["scan_touched_cells"] = scan.delta.size();
  const mapping::TraversabilityMap before = layer;
  j["traversability_delta_ms"] =
      bench::time_it(
          repeat, [&] { layer = before; },
          [&] { mapping::update_traversability(layer, map, scan.delta, tp); })
          .best_s *
      1e3;
  const planning::PatchGraph graph_before = graph;
  planning::PatchGraph updated;
  const double graph_delta =
      bench::time_it(
          repeat, [&] { updated = graph_before; },
          [&] { planning::update_patch_graph(updated, map, layer, scan.delta, tp); })
          .best_s;
  j["graph_delta_ms"] = graph_delta * 1e3;
  j["graph_delta_share"] = graph_delta / graph_full;
  j["graph_delta_equals_full"] = updated == planning::build_patch_graph(map, layer);
  t0 = std::chrono::steady_clock::now();
  planner.update(map, scan.delta);
  j["planner_delta_ms"] = seconds_since(t0) * 1e3;

  // A local change for comparison: 2 x 2 m of cells near the source raised by 1 cm.
  {
    const mapping::CellIndex c0 = map.cell_at(sensor.x() - 1.0, sensor.y() - 1.0);
    std::vector<mapping::CellEdit> edit;
    for (int dy = 0; dy < 20; ++dy) {
      for (int dx = 0; dx < 20; ++dx) {
        const mapping::CellIndex c{c0.x + dx, c0.y + dy};
        std::vector<mapping::Patch> cell(map.patches(c).begin(), map.patches(c).end());
        if (cell.empty()) continue;
        cell.front().mean += 0.01f;
        edit.push_back({c, cell});
      }
    }
    const mapping::MapDelta local = mapping::apply_edits(map, edit);
    const mapping::TraversabilityMap layer_before = layer;
    j["local_traversability_ms"] =
        bench::time_it(
            repeat, [&] { layer = layer_before; },
            [&] { mapping::update_traversability(layer, map, local, tp); })
            .best_s *
        1e3;
    const planning::PatchGraph g_before = planner.graph();
    planning::PatchGraph g_local;
    j["local_graph_ms"] = bench::time_it(
                              repeat, [&] { g_local = g_before; },
                              [&] { planning::update_patch_graph(g_local, map, layer, local, tp); })
                              .best_s *
                          1e3;
    t0 = std::chrono::steady_clock::now();
    planner.update(map, local);
    j["local_planner_ms"] = seconds_since(t0) * 1e3;
  }

  // A change of 5 % of the cells (scans around the path, and a wall across it), then the replan.
  std::uint32_t a = 0, b = 0;
  planning::PlanResult current;
  while (current.status != planning::PlanStatus::exact) {
    a = draw_node(planner.graph(), rng);
    b = draw_node(planner.graph(), rng);
    if ((planner.graph().centre[a] - planner.graph().centre[b]).head<2>().norm() < 20.0f) continue;
    current = planner.plan(planner.graph().centre[a].cast<double>(),
                           planner.graph().centre[b].cast<double>());
  }
  std::size_t cells = 0;
  map.for_each_cell([&](mapping::CellIndex, mapping::PatchRange) { ++cells; });
  mapping::MapDelta change = mapping::full_delta(0, 0);
  bool first = true;
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < current.waypoints.size(); ++i)
    length += (current.waypoints[i + 1] - current.waypoints[i]).norm();
  for (std::uint32_t k = 0; first || change.size() < cells / 20; ++k) {
    // Scans from points along the path ahead of the robot (ground it will drive on), 2.7 m
    // apart, from 2 m past its position on.
    double s = 2.0 + std::fmod(2.7 * k, std::max(0.1, length - 2.0));
    std::size_t i = 0;
    while ((current.waypoints[i + 1] - current.waypoints[i]).norm() < s)
      s -= (current.waypoints[i + 1] - current.waypoints[i]).norm(), ++i;
    const Eigen::Vector3d w =
        current.waypoints[i] + s * (current.waypoints[i + 1] - current.waypoints[i]).normalized();
    const Eigen::Vector3d at = w + Eigen::Vector3d(0, 0, 0.6);
    const mapping::InsertStats st = mapping::insert_scan(map, bench::scan_of_map(map, at, 10 + k));
    change = first ? st.delta : mapping::compose(change, st.delta);
    first = false;
  }
  // The wall: across the middle of the path's longest segment, 3 m wide.
  std::size_t longest = 0;
  for (std::size_t i = 0; i + 1 < current.waypoints.size(); ++i) {
    if ((current.waypoints[i + 1] - current.waypoints[i]).norm() >
        (current.waypoints[longest + 1] - current.waypoints[longest]).norm()) {
      longest = i;
    }
  }
  const Eigen::Vector3d p = 0.5 * (current.waypoints[longest] + current.waypoints[longest + 1]);
  const Eigen::Vector2d along =
      (current.waypoints[longest + 1] - current.waypoints[longest]).head<2>().normalized();
  std::vector<mapping::CellEdit> wall;
  for (double s = -1.5; s <= 1.5; s += 0.05) {
    const mapping::CellIndex c = map.cell_at(p.x() - along.y() * s, p.y() + along.x() * s);
    wall.push_back({c, {bench::patch_at(static_cast<float>(p.z()) + 1.0f)}});
    wall.back().patches[0].depth = 1.5f;
    wall.back().patches[0].set_vertical(true);
  }
  change = mapping::compose(change, mapping::apply_edits(map, wall));
  j["change_cells"] = change.size();
  j["change_share"] = static_cast<double>(change.size()) / static_cast<double>(cells);
  t0 = std::chrono::steady_clock::now();
  mapping::update_traversability(layer, map, change, tp);
  const double trav_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  planner.update(map, change);
  const double update_s = seconds_since(t0);
  // The robot goes on from the first waypoint the change left on traversable ground (the noisy
  // scans may have made the very start too rough to stand on).
  std::vector<Eigen::Vector3d> rest = current.waypoints;
  while (rest.size() > 2) {
    const auto ref = planner.patch_at(rest.front());
    if (ref && planner.graph().traversable(*planner.graph().node(*ref))) break;
    rest.erase(rest.begin());
  }
  t0 = std::chrono::steady_clock::now();
  const planning::Revalidation rv = planner.revalidate(rest);
  const double replan_s = seconds_since(t0);
  j["change_traversability_ms"] = trav_s * 1e3;
  j["change_planner_update_ms"] = update_s * 1e3;
  j["change_revalidate_replan_ms"] = replan_s * 1e3;
  j["change_replan_ms"] = (update_s + replan_s) * 1e3;
  j["change_path_was_invalid"] = !rv.check.valid;
  j["change_waypoints_skipped"] = current.waypoints.size() - rest.size();
  j["change_replan_status"] = planning::to_string(rv.plan.status);
  j["change_replan_message"] = rv.plan.message;
  j["change_check_reason"] = rv.check.reason;
  return j;
}

void print(const nlohmann::json& a, const nlohmann::json& b) {
  auto num = [](const nlohmann::json& j, const char* key, const char* fmt) {
    char buf[64];
    if (!j.contains(key) || !j[key].is_number()) return std::string("-");
    std::snprintf(buf, sizeof buf, fmt, j[key].get<double>());
    return std::string(buf);
  };
  const struct {
    const char *label, *key, *fmt, *target;
  } rows[] = {
      {"patches", "patches", "%.0f", ""},
      {"traversability, full [ms]", "traversability_full_ms", "%.1f", ""},
      {"traversability, one scan's delta [ms]", "traversability_delta_ms", "%.1f", ""},
      {"  cells the scan touched", "scan_touched_cells", "%.0f", ""},
      {"patch graph, full [ms]", "graph_full_ms", "%.1f", ""},
      {"patch graph, one scan's delta [ms]", "graph_delta_ms", "%.2f", ""},
      {"  delta / full", "graph_delta_share", "%.3f", "<= 0.10"},
      {"planner update (graph + roadmap), one scan [ms]", "planner_delta_ms", "%.1f", ""},
      {"2 x 2 m change: traversability update [ms]", "local_traversability_ms", "%.2f", ""},
      {"2 x 2 m change: patch graph update [ms]", "local_graph_ms", "%.2f", ""},
      {"2 x 2 m change: planner update [ms]", "local_planner_ms", "%.2f", ""},
      {"Dijkstra to all patches [ms]", "dijkstra_all_ms", "%.1f", "<= 30 (campus)"},
      {"travel_costs (Dijkstra + numbering) [ms]", "travel_costs_ms", "%.1f", ""},
      {"planner construction, graph + roadmap [s]", "planner_build_s", "%.2f", ""},
      {"roadmap vertices", "roadmap_vertices", "%.0f", ""},
      {"query median [ms]", "query_median_ms", "%.1f", ""},
      {"query p95 [ms]", "query_p95_ms", "%.1f", "<= 20"},
      {"query max [ms]", "query_max_ms", "%.1f", "<= 40"},
      {"queries exact (of those run)", "queries_exact", "%.0f", ""},
      {"OMPL cost / optimum, median", "cost_ratio_median", "%.3f", "<= 1.05"},
      {"OMPL cost / optimum, max", "cost_ratio_max", "%.3f", "<= 1.10"},
      {"5 % change: cells changed", "change_cells", "%.0f", ""},
      {"  share of the map's cells", "change_share", "%.3f", ""},
      {"  traversability update [ms]", "change_traversability_ms", "%.1f", ""},
      {"  planner update [ms]", "change_planner_update_ms", "%.1f", ""},
      {"  revalidate + replan [ms]", "change_revalidate_replan_ms", "%.1f", ""},
      {"  replan total (update + replan) [ms]", "change_replan_ms", "%.1f", "<= 30"},
  };
  std::printf("%-50s %14s %14s   %s\n", "", "synthetic", "campus", "target");
  for (const auto& r : rows) {
    std::printf("%-50s %14s %14s   %s\n", r.label, num(a, r.key, r.fmt).c_str(),
                num(b, r.key, r.fmt).c_str(), r.target);
  }
  for (const nlohmann::json* j : {&a, &b}) {
    if (j->is_null()) continue;
    std::printf(
        "%s: graph delta equals full build: %s; path invalid after the change: %s, replan: %s\n",
        (*j)["map"].get<std::string>().c_str(),
        (*j)["graph_delta_equals_full"].get<bool>() ? "yes" : "NO",
        (*j)["change_path_was_invalid"].get<bool>() ? "yes" : "no",
        (*j)["change_replan_status"].get<std::string>().c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(argc, argv,
                           {{"--map", ""},
                            {"--maps", "both"},
                            {"--repeat", "5"},
                            {"--queries", "50"},
                            {"--json", "planning_bench.json"},
                            {"--roadmap-neighbours", "-1"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("planning_bench") << "\n";
    return 2;
  }
  const std::string which = flags.text("--maps"), map_path = flags.text("--map");
  const int repeat = std::max(1, flags.integer("--repeat")),
            queries = std::max(1, flags.integer("--queries"));
  planning::PlannerParams params;                    // the defaults, a 1 s time limit per query
  if (flags.integer("--roadmap-neighbours") >= 0) {  // -1: the planner's default
    params.roadmap_neighbours = static_cast<unsigned>(flags.integer("--roadmap-neighbours"));
  }
  try {
    nlohmann::json synthetic, campus;
    if (which == "both" || which == "synthetic") {
      synthetic =
          run(bench::synthetic_terrain(), "synthetic 45 x 45 m terrain", repeat, queries, params);
    }
    if (which == "both" || which == "campus") {
      mapping::MlsMap truth;
      if (map_path.empty()) {
        const sim::RayCaster world(
            sim::load_world(std::string(STRATA_SOURCE_DIR) + "/data/worlds/campus.sdf"));
        truth = sim::ground_truth_map(world);
      } else {
        truth = mapping::load_map(map_path);
      }
      campus = run(std::move(truth), map_path.empty() ? "campus ground truth" : map_path, repeat,
                   queries, params);
    }
    std::printf(
        "strata planning benchmark, %u threads, best of %d, %d queries per map, roadmap neighbours "
        "%u\n\n",
        std::thread::hardware_concurrency(), repeat, queries, params.roadmap_neighbours);
    print(synthetic, campus);
    const nlohmann::json j = {{"threads", std::thread::hardware_concurrency()},
                              {"synthetic", synthetic},
                              {"campus", campus}};
    data::write_file_atomically(flags.text("--json"), j.dump(2) + "\n");
    std::printf("\nwrote %s\n", flags.text("--json").c_str());
  } catch (const std::exception& e) {
    std::cerr << "planning_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
