// Monte Carlo localization benchmark: one update (1,000 particles, 500 beams) on the MLS map of
// the analytic room, the tracking error it keeps, and a global localization.
// Usage: mcl_bench [--repeat N] [--json FILE]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/estimation/mcl.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <string>
#include <thread>

#include "bench_flags.hpp"
#include "bench_timer.hpp"

// estimation_bench includes this file with STRATA_BENCH_ENTRY renamed, to run it in one go.
#ifndef STRATA_BENCH_ENTRY
#define STRATA_BENCH_ENTRY main
#endif
int STRATA_BENCH_ENTRY(int argc, char** argv) {
  using namespace strata;
  const bench::Flags flags(argc, argv, {{"--repeat", "20"}, {"--json", "mcl_bench.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("mcl_bench") << "\n";
    return 2;
  }
  const int repeat = std::max(1, flags.integer("--repeat"));
  const std::string json_path = flags.text("--json");
  const data::AnalyticScene room = data::demo_room_scene();
  const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
  const Eigen::Isometry3d mount(Eigen::Translation3d(0, 0, 0.6));
  mapping::MlsMap map;
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{0, 0}, {-3, -2}, {-3, 2}, {3, -2}, {3, 2}}) {
    mapping::insert_scan(
        map, data::simulate_scan(room, Eigen::Translation3d(x, y, 0) * mount, dirs, 30.0, 0.01, 3));
  }
  const Eigen::Isometry3d truth =
      Eigen::Translation3d(1.0, -1.0, 0.0) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  const auto scan = data::simulate_scan(room, truth * mount, dirs, 30.0, 0.01, 9).points;

  estimation::MclParams params;  // 1,000 particles, 500 beams
  estimation::MonteCarloLocalization mcl(map, nullptr, params);
  const bench::Timing t = bench::time_it(
      repeat, [&] { mcl.init_gaussian(1.0, -1.0, 0.4, 0.0, 0.1, 0.05); },
      [&] { mcl.update(scan, mount); });
  const estimation::PoseEstimate e = mcl.estimate();
  const double err = std::hypot(e.x - 1.0, e.y + 1.0);

  estimation::MonteCarloLocalization global(map, nullptr, params);
  global.init_global();
  const bench::Timing tg = bench::time_it(
      1, [] {}, [&] { global.update(scan, mount); });

  nlohmann::json j = {{"particles", params.num_particles},
                      {"beams", params.max_beams},
                      {"threads", std::thread::hardware_concurrency()},
                      {"update_ms_best", t.best_s * 1e3},
                      {"update_ms_median", t.median_s * 1e3},
                      {"error_after_one_update_m", err},
                      {"global_particles", params.global_particles},
                      {"global_update_ms", tg.best_s * 1e3}};
  std::printf("strata MCL benchmark: %d particles x %d beams, %u threads, %d runs\n\n",
              params.num_particles, params.max_beams, std::thread::hardware_concurrency(), repeat);
  std::printf("update, best        %8.2f ms   (target <= 20 ms)\n", t.best_s * 1e3);
  std::printf("update, median      %8.2f ms\n", t.median_s * 1e3);
  std::printf("position error      %8.3f m after one update from a 0.1 m / 3 degree prior\n", err);
  std::printf("global update       %8.1f ms   (%d particles)\n", tg.best_s * 1e3,
              params.global_particles);
  data::write_file_atomically(json_path, j.dump(2) + "\n");
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
