// pipeline_bench, the layer part: after one scan, each layer derived from the map (traversability,
// registration's wall lines, MCL's candidate patches) updated from the scan's delta against
// recomputing it in full, on the map the campus log builds.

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
  // The map of all scans but the last, at their corrected poses; then the last one's delta.
  const std::size_t last = run.trajectory.size() - 1;
  mapping::MlsMap map(p.map);
  mapping::InsertParams quiet = p.insert;
  quiet.record_delta = false;
  const auto scan_at = [&](std::size_t k) {
    data::SourceScan s = source->read(k);
    s.scan.T_world_sensor = run.trajectory[k] * s.T_base_sensor;
    return s.scan;
  };
  for (std::size_t k = 0; k < last; ++k) mapping::insert_scan(map, scan_at(k), quiet);
  mapping::TraversabilityMap trav = mapping::compute_traversability(map, p.traversability);
  const mapping::TraversabilityMap trav_before = trav;
  const estimation::RegistrationMapLayer walls(map, p.registration.refine.wall_search_cells);
  const estimation::MonteCarloLocalization mcl(map, &trav, p.mcl);
  const mapping::MapDelta delta = mapping::insert_scan(map, scan_at(last), p.insert).delta;

  std::optional<mapping::TraversabilityMap> t_copy;
  std::optional<estimation::RegistrationMapLayer> w_copy;
  std::optional<estimation::MonteCarloLocalization> m_copy;
  const Timing trav_delta = time_it(repeat, [&] { t_copy = trav_before; },
                                    [&] { mapping::update_traversability(*t_copy, map, delta, p.traversability); });
  const Timing trav_full = time_it(repeat, [] {}, [&] { t_copy = mapping::compute_traversability(map, p.traversability); });
  mapping::update_traversability(trav, map, delta, p.traversability);  // MCL reads the current one
  const Timing walls_delta = time_it(repeat, [&] { w_copy = walls; }, [&] { w_copy->update(map, delta); });
  const Timing walls_full = time_it(repeat, [] {}, [&] {
    w_copy.emplace(map, p.registration.refine.wall_search_cells);
  });
  const Timing mcl_delta = time_it(repeat, [&] { m_copy.emplace(mcl); }, [&] { m_copy->update(map, delta); });
  const Timing mcl_full = time_it(repeat, [&] { m_copy.emplace(mcl); },
                                  [&] { m_copy->update(map, mapping::full_delta(map.revision(), map.revision())); });

  std::printf("derived layers after one scan (%zu cells touched) on the campus log's map (%zu patches), best of %d:\n",
              delta.size(), map.patch_count(), repeat);
  nlohmann::json j = {{"patches", map.patch_count()}, {"cells_touched", delta.size()}};
  double sum_delta = 0, sum_full = 0;
  for (const auto& [name, d, f] : std::vector<std::tuple<const char*, Timing, Timing>>{
           {"traversability", trav_delta, trav_full},
           {"registration walls", walls_delta, walls_full},
           {"MCL candidates", mcl_delta, mcl_full}}) {
    std::printf("  %-20s delta %8.2f ms, full %8.2f ms: %5.1f %%\n", name, 1e3 * d.best_s, 1e3 * f.best_s,
                100 * d.best_s / f.best_s);
    j[name] = {{"delta_ms", 1e3 * d.best_s}, {"full_ms", 1e3 * f.best_s}, {"ratio", d.best_s / f.best_s}};
    sum_delta += d.best_s;
    sum_full += f.best_s;
  }
  std::printf("  %-20s delta %8.2f ms, full %8.2f ms: %5.1f %% (target <= 10 %%)\n\n", "all three", 1e3 * sum_delta,
              1e3 * sum_full, 100 * sum_delta / sum_full);
  j["all"] = {{"delta_ms", 1e3 * sum_delta}, {"full_ms", 1e3 * sum_full}, {"ratio", sum_delta / sum_full}};
  return j;
}

}  // namespace strata::bench
