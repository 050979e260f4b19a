// How few 3D scans can reach a coverage at all (issue 9's "0.95 within 15 scans" target):
// scans simulated from every place on a grid of the world's reachable ground, each scored by the
// reference patches of coverage (the ground truth's horizontal patches reachable from the start)
// it hits, then the greedy order of scans that covers the most. Optimistic on purpose: travel is
// free, a site need not leave the footprint room, and a hit counts as covered. It prints the hard
// bound (the target share over the best single scan's share: no run can do with fewer scans),
// the greedy order, and the coverage the loop would count (explored patches) once the greedy
// scans are inserted into a map at their true poses.
// Usage: coverage_bound [--world FILE] [--robot FILE] [--start x,y] [--spacing 0.4]
//                       [--target 0.95] [--json FILE]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/exploration/coverage.hpp>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/ray_caster.hpp>
#include <strata/sim/world.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "bench_flags.hpp"

namespace {

using namespace strata;

// Heights of the surfaces a scan hit, per cell of the map grid.
using HitCells = std::unordered_map<std::uint64_t, std::vector<float>>;

std::uint64_t key(const mapping::CellIndex& c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

// Which of the reference patches (CoverageReference::points) `hits` covers.
std::vector<bool> covered_by(const exploration::CoverageReference& reference,
                             const mapping::MlsMap& grid, const HitCells& hits, double tolerance) {
  std::vector<bool> out;
  out.reserve(reference.size());
  for (const Eigen::Vector3d& p : reference.points()) {
    const auto it = hits.find(key(grid.cell_at(p.x(), p.y())));
    bool hit = false;
    if (it != hits.end()) {
      for (float z : it->second) hit = hit || std::abs(z - p.z()) <= tolerance;
    }
    out.push_back(hit);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(
      argc, argv,
      {{"--world", std::string(STRATA_SOURCE_DIR) + "/data/worlds/indoor.sdf"},
       {"--robot", std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf"},
       {"--spacing", "0.4"},
       {"--target", "0.95"},
       {"--start", "0,0"},
       {"--json", "coverage_bound.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("coverage_bound") << "\n";
    return 2;
  }
  try {
    const double spacing = flags.real("--spacing"), target = flags.real("--target");
    if (!(spacing > 0.0) || !(target > 0.0 && target <= 1.0))
      throw std::invalid_argument("--spacing must be > 0 and --target in (0, 1]");
    double sx = 0.0, sy = 0.0;
    if (std::sscanf(flags.text("--start").c_str(), "%lf,%lf", &sx, &sy) != 2)
      throw std::invalid_argument("--start must be x,y");
    const sim::RayCaster caster(sim::load_world(flags.text("--world")));
    const robot::RobotModel model = robot::load_robot_model(flags.text("--robot"));
    const auto lines = robot::scan_lines(robot::scan_pattern_for(model.laser()), model);
    const mapping::MlsMap truth = sim::ground_truth_map(caster);
    const mapping::PatchRange at_start = truth.patches(truth.cell_at(sx, sy));
    const std::optional<int> level = mapping::closest_level(at_start, 0.0f, 0.5f);
    if (!level) throw std::invalid_argument("--start stands on no ground within 0.5 m of z = 0");
    const exploration::CoverageReference reference(truth, {sx, sy, at_start[*level].mean});
    const std::size_t n = reference.size();
    const double tolerance = exploration::CoverageParams{}.height_tolerance;

    // Scan sites: reference patches on a grid of `spacing`, the robot standing on their floor.
    std::vector<Eigen::Vector3d> sites;
    const int stride = std::max(1, static_cast<int>(std::lround(spacing / truth.resolution())));
    for (const Eigen::Vector3d& p : reference.points()) {
      const mapping::CellIndex c = truth.cell_at(p.x(), p.y());
      if (c.x % stride == 0 && c.y % stride == 0) sites.push_back(p);
    }

    std::vector<std::vector<bool>> sets;
    std::size_t best_single = 0;
    const auto site_pose = [&](std::size_t i) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = sites[i] - Eigen::Vector3d(0, 0, model.ground_z());
      return T;
    };
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const Eigen::Isometry3d T = site_pose(i);
      sim::LidarParams lp;
      lp.seed = i + 1;
      const data::Scan scan = sim::simulate_scan(caster, model, lines, T, lp);
      HitCells hits;
      const Eigen::Isometry3d T_world_sensor = T * model.T_base_sensor();
      for (const Eigen::Vector3f& q : scan.points) {
        const Eigen::Vector3d w = T_world_sensor * q.cast<double>();
        hits[key(truth.cell_at(w.x(), w.y()))].push_back(static_cast<float>(w.z()));
      }
      sets.push_back(covered_by(reference, truth, hits, tolerance));
      best_single = std::max<std::size_t>(
          best_single,
          static_cast<std::size_t>(std::count(sets.back().begin(), sets.back().end(), true)));
    }

    // Greedy maximum coverage.
    std::vector<bool> covered(n, false);
    std::size_t count = 0, scans = 0;
    std::vector<std::size_t> chosen;
    nlohmann::json order = nlohmann::json::array();
    std::printf("strata coverage bound: %s, %zu reference patches, %zu scan sites %.2f m apart\n",
                flags.text("--world").c_str(), n, sites.size(), spacing);
    std::printf("best single scan covers %zu (%.3f); hard bound for %.2f: >= %.1f scans\n",
                best_single, static_cast<double>(best_single) / n, target,
                target * n / static_cast<double>(best_single));
    std::printf("%6s %8s %8s %9s\n", "scans", "x [m]", "y [m]", "coverage");
    while (static_cast<double>(count) < target * n && scans < sites.size()) {
      std::size_t best = 0, gain = 0;
      for (std::size_t i = 0; i < sets.size(); ++i) {
        std::size_t g = 0;
        for (std::size_t k = 0; k < n; ++k) g += sets[i][k] && !covered[k];
        if (g > gain) gain = g, best = i;
      }
      if (gain == 0) break;
      for (std::size_t k = 0; k < n; ++k) covered[k] = covered[k] || sets[best][k];
      count += gain;
      chosen.push_back(best);
      ++scans;
      const double c = static_cast<double>(count) / n;
      std::printf("%6zu %8.2f %8.2f %9.3f\n", scans, sites[best].x(), sites[best].y(), c);
      order.push_back({{"x", sites[best].x()}, {"y", sites[best].y()}, {"coverage", c}});
    }
    // The greedy scans inserted into a map as the loop inserts them (true poses): the coverage
    // the loop would count, explored patches only.
    mapping::MlsMap built;
    exploration::ExplorationLayer layer;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      sim::LidarParams lp;
      lp.seed = chosen[k] + 1;
      const data::Scan scan = sim::simulate_scan(caster, model, lines, site_pose(chosen[k]), lp);
      const mapping::InsertStats st = mapping::insert_scan(built, scan);
      layer.update(built, st.delta);
    }
    const double explored = reference.coverage(built, layer, Eigen::Isometry3d::Identity());
    std::printf("those %zu scans inserted into a map: coverage %.3f (explored patches)\n",
                chosen.size(), explored);
    nlohmann::json report;
    report["explored_coverage"] = explored;
    report["world"] = flags.text("--world");
    report["reference_patches"] = n;
    report["sites"] = sites.size();
    report["spacing_m"] = spacing;
    report["best_single_scan"] = best_single;
    report["target"] = target;
    report["greedy_scans"] = scans;
    report["greedy_coverage"] = static_cast<double>(count) / n;
    report["greedy_order"] = order;
    data::write_file_atomically(flags.text("--json"), report.dump(2) + "\n");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "coverage_bound: " << e.what() << "\n";
    return 1;
  }
}
