// Simulator benchmark: laser simulation speed (rays/s through Embree) of the paper's full
// 58,644-ray pan-tilt pattern in campus.sdf, on all cores (TBB over laser lines, Embree packets of
// 8 rays per call) and on one, plus the ground-truth MLS of the whole world. Prints a table and
// writes JSON. Usage: sim_bench [--world FILE] [--robot FILE] [--repeat N] [--json FILE]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/simulated_robot.hpp>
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

struct Site {
  const char* name;
  double x, y, yaw;
};

// Where the robot scans from: open ground at the start, among buildings and lamps, by the bridge,
// at the abysm, facing the steep slope.
const Site kSites[] = {{"origin (start)", 0.0, 0.0, 0.0},
                       {"street by the lamps", -5.0, -8.0, 0.5},
                       {"under the bridge", -15.0, 12.0, 0.0},
                       {"abysm rim", 8.0, -13.0, 0.0},
                       {"below the steep slope", 0.5, 21.0, 0.0}};

}  // namespace

int main(int argc, char** argv) {
  const strata::bench::Flags flags(
      argc, argv,
      {{"--world", std::string(STRATA_SOURCE_DIR) + "/data/worlds/campus.sdf"},
       {"--robot", std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf"},
       {"--repeat", "20"},
       {"--json", "sim_bench.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("sim_bench") << "\n";
    return 2;
  }
  const std::string world_path = flags.text("--world"), robot_path = flags.text("--robot");
  const std::string json_path = flags.text("--json");
  const int repeat = std::max(1, flags.integer("--repeat"));
  try {
    const sim::World world = sim::load_world(world_path);
    std::size_t triangles = 0;
    for (const auto& o : world.objects) triangles += o.mesh.triangles.size();
    Timing t_build{};
    std::unique_ptr<sim::RayCaster> caster;
    t_build = time_it(
        1, [] {}, [&] { caster = std::make_unique<sim::RayCaster>(world); });
    const robot::RobotModel model = robot::load_robot_model(robot_path);
    const auto lines = robot::scan_lines(robot::scan_pattern_for(model.laser()), model);
    const std::size_t rays = lines.size() * static_cast<std::size_t>(model.laser().samples);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());

    nlohmann::json report;
    report["world"] = world_path;
    report["objects"] = world.objects.size();
    report["triangles"] = triangles;
    report["scene_build_s"] = t_build.best_s;
    report["rays_per_scan"] = rays;
    report["cores"] = cores;
    report["repeat"] = repeat;
    report["target_rays_per_s"] = 5e6;

    std::printf(
        "strata simulator benchmark: %s (%zu objects, %zu triangles; Embree scene built in %.3f "
        "s)\n",
        world_path.c_str(), world.objects.size(), triangles, t_build.best_s);
    std::printf("pattern: %zu lines x %d beams = %zu rays; %u cores; best of %d\n\n", lines.size(),
                model.laser().samples, rays, cores, repeat);
    std::printf("%-24s %8s %14s %14s %14s\n", "site", "hits", "all cores", "one core",
                "scan+assembly");
    std::printf("%-24s %8s %14s %14s %14s\n", "", "", "[M rays/s]", "[M rays/s]", "[M rays/s]");
    double worst_parallel = INFINITY;
    for (const Site& s : kSites) {
      sim::SimulatedRobot robot(*caster, model, s.x, s.y, s.yaw);
      const Eigen::Isometry3d T = robot.true_pose_for_evaluation();
      sim::LidarParams par, ser;
      ser.parallel = false;
      std::vector<float> ranges;
      const Timing tp = time_it(
          repeat, [] {}, [&] { ranges = sim::simulate_ranges(*caster, model, lines, T, par); });
      const Timing ts = time_it(
          std::max(1, repeat / 4), [] {},
          [&] { ranges = sim::simulate_ranges(*caster, model, lines, T, ser); });
      data::Scan scan;
      const Timing ta = time_it(
          repeat, [] {}, [&] { scan = sim::simulate_scan(*caster, model, lines, T, par); });
      std::size_t hits = 0;
      for (float r : ranges) hits += std::isfinite(r);
      const double n = static_cast<double>(rays);
      worst_parallel = std::min(worst_parallel, n / tp.best_s);
      report["sites"].push_back({{"name", s.name},
                                 {"x", s.x},
                                 {"y", s.y},
                                 {"yaw", s.yaw},
                                 {"hits", hits},
                                 {"points", scan.points.size()},
                                 {"rays_per_s_all_cores", n / tp.best_s},
                                 {"median_rays_per_s_all_cores", n / tp.median_s},
                                 {"rays_per_s_one_core", n / ts.best_s},
                                 {"rays_per_s_with_assembly", n / ta.best_s},
                                 {"scan_s", ta.best_s}});
      std::printf("%-24s %8zu %14.2f %14.2f %14.2f\n", s.name, hits, n / tp.best_s * 1e-6,
                  n / ts.best_s * 1e-6, n / ta.best_s * 1e-6);
    }
    report["worst_site_rays_per_s_all_cores"] = worst_parallel;
    report["meets_target"] = worst_parallel >= 5e6;
    std::printf("\nworst site, all cores: %.2f M rays/s (target >= 5 M rays/s: %s)\n",
                worst_parallel * 1e-6, worst_parallel >= 5e6 ? "met" : "NOT met");

    mapping::MlsMap truth;
    const Timing tg = time_it(
        std::max(1, repeat / 10), [] {}, [&] { truth = sim::ground_truth_map(*caster); });
    report["ground_truth"] = {{"resolution", truth.resolution()},
                              {"patches", truth.patch_count()},
                              {"seconds", tg.best_s}};
    std::printf("ground-truth MLS of the whole world at %.2f m: %zu patches in %.2f s\n",
                truth.resolution(), truth.patch_count(), tg.best_s);
    data::write_file_atomically(json_path, report.dump(2) + "\n");
    std::printf("\nwrote %s\n", json_path.c_str());
  } catch (const std::exception& e) {
    std::cerr << "sim_bench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
