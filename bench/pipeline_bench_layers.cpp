// pipeline_bench, the layer part: after one scan, each layer derived from the map (traversability,
// registration's wall lines, MCL's candidate patches) updated from the scan's delta against
// recomputing it in full, on the map the campus log builds (about 200,000 patches). The scans
// are scans of the log at a quarter, half, three quarters and the end of the route, inserted once
// more at their corrected poses: the delta of a real scan on the full-size map.

#include <algorithm>
#include <cstdio>
#include <optional>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/registration_map_layer.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/traversability.hpp>

#include "bench_timer.hpp"
#include "build_map/build_map_config.hpp"
#include "pipeline_bench.hpp"

namespace strata::bench {

nlohmann::json bench_layers(const std::string& log_dir, const PipelineRun& run, int repeat) {
  const auto source = data::open_scan_log(log_dir);
  apps::config::StackConfig config;
  std::vector<std::string> notes;
  apps::apply_source_profile(source->info(), config, notes);
  if (!config_file().empty()) apps::config::load_config(config_file(), config);
  const estimation::MappingPipelineParams& p = config.pipeline;
  mapping::MlsMap map = run.map;
  mapping::TraversabilityMap trav = mapping::compute_traversability(map, p.traversability);
  estimation::RegistrationMapLayer walls(map, p.registration.refine.wall_search_cells);
  estimation::MonteCarloLocalization mcl(map, &trav, p.mcl);
  const std::size_t cells = [&] {
    std::size_t n = 0;
    map.for_each_cell([&](mapping::CellIndex, mapping::PatchRange) { ++n; });
    return n;
  }();
  std::printf(
      "derived layers after one scan on the campus log's map (%zu patches, %zu cells), best of "
      "%d:\n",
      map.patch_count(), cells, repeat);
  nlohmann::json j = {
      {"patches", map.patch_count()}, {"cells", cells}, {"scans", nlohmann::json::array()}};
  std::vector<double> ratios;
  const std::size_t n = run.trajectory.size();
  for (const std::size_t k : {n / 4, n / 2, 3 * n / 4, n - 1}) {
    data::SourceScan s = source->read(k);
    s.scan.T_world_sensor = run.trajectory[k] * s.T_base_sensor;
    const mapping::TraversabilityMap trav_before = trav;
    const mapping::MapDelta delta = mapping::insert_scan(map, s.scan, p.insert).delta;

    std::optional<mapping::TraversabilityMap> t_copy;
    std::optional<estimation::RegistrationMapLayer> w_copy;
    std::optional<estimation::MonteCarloLocalization> m_copy;
    const Timing trav_delta = time_it(
        repeat, [&] { t_copy = trav_before; },
        [&] { mapping::update_traversability(*t_copy, map, delta, p.traversability); });
    const Timing trav_full = time_it(
        repeat, [] {}, [&] { t_copy = mapping::compute_traversability(map, p.traversability); });
    mapping::update_traversability(trav, map, delta,
                                   p.traversability);  // MCL reads the current one
    const Timing walls_delta = time_it(
        repeat, [&] { w_copy = walls; }, [&] { w_copy->update(map, delta); });
    const Timing walls_full = time_it(
        repeat, [] {}, [&] { w_copy.emplace(map, p.registration.refine.wall_search_cells); });
    const Timing mcl_delta = time_it(
        repeat, [&] { m_copy.emplace(mcl); }, [&] { m_copy->update(map, delta); });
    const Timing mcl_full = time_it(
        repeat, [&] { m_copy.emplace(mcl); },
        [&] { m_copy->update(map, mapping::full_delta(map.revision(), map.revision())); });
    walls.update(map, delta);
    mcl.update(map, delta);

    const double d = trav_delta.best_s + walls_delta.best_s + mcl_delta.best_s;
    const double f = trav_full.best_s + walls_full.best_s + mcl_full.best_s;
    ratios.push_back(d / f);
    std::printf("  scan %3zu (%5zu cells touched, %4.1f %% of the map's):\n", k, delta.size(),
                100.0 * static_cast<double>(delta.size()) / static_cast<double>(cells));
    nlohmann::json js = {{"scan", k}, {"cells_touched", delta.size()}};
    for (const auto& [name, td, tf] : std::vector<std::tuple<const char*, Timing, Timing>>{
             {"traversability", trav_delta, trav_full},
             {"registration walls", walls_delta, walls_full},
             {"MCL candidates", mcl_delta, mcl_full}}) {
      std::printf("    %-20s delta %7.2f ms, full %7.2f ms: %5.1f %%\n", name, 1e3 * td.best_s,
                  1e3 * tf.best_s, 100 * td.best_s / tf.best_s);
      js[name] = {{"delta_ms", 1e3 * td.best_s},
                  {"full_ms", 1e3 * tf.best_s},
                  {"ratio", td.best_s / tf.best_s}};
    }
    std::printf("    %-20s delta %7.2f ms, full %7.2f ms: %5.1f %% (target <= 10 %%)\n",
                "all three", 1e3 * d, 1e3 * f, 100 * d / f);
    js["all"] = {{"delta_ms", 1e3 * d}, {"full_ms", 1e3 * f}, {"ratio", d / f}};
    j["scans"].push_back(js);
  }
  std::sort(ratios.begin(), ratios.end());
  j["median_ratio"] = 0.5 * (ratios[1] + ratios[2]);
  std::printf("  median of the four: %.1f %% of a full recomputation\n\n",
              100 * j["median_ratio"].get<double>());
  return j;
}

}  // namespace strata::bench
