#pragma once
// Analytic maps and run folders for the viewer tests, written by the tests themselves.

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <functional>
#include <strata/data/atomic_file.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/estimation/g2o_io.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/mapping/mls_map.hpp>
#include <string>
#include <vector>

namespace strata::viewer::test {

/// Cells [0, nx) x [0, ny) each with one horizontal patch at height(x, y).
inline mapping::MlsMap flat_map(int nx, int ny, const std::function<float(int, int)>& height) {
  mapping::MlsMap map;
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      mapping::Patch p;
      p.mean = height(x, y);
      p.variance = 1e-4f;
      p.count = 10;
      map.set_patches({x, y}, &p, 1);
    }
  }
  return map;
}

/// 8 x 4 m: the west half (x < 4 m) at 0 m, the east half 1 m higher.
inline mapping::MlsMap two_levels() {
  return flat_map(80, 40, [](int x, int) { return x < 40 ? 0.0f : 1.0f; });
}

/// The poses of the fixture run: three scans on a 10 x 10 m floor.
inline std::vector<Eigen::Vector3d> fixture_poses() { return {{2, 2, 0}, {5, 5, 0}, {8, 3, 0}}; }

/// Which files a fixture run folder gets besides map.mls.
struct RunFiles {
  bool trajectory = true, ground_truth = true, decisions = true, paths = true, metrics = true,
       graph = false;
};

/// Writes a run folder on a flat 10 x 10 m floor: three scans, two decisions (after scans 0
/// and 1, to the second and third pose), their paths, metrics per scan, optionally graph.g2o.
inline void write_run(const std::filesystem::path& dir, const RunFiles& files = {}) {
  std::filesystem::create_directories(dir);
  mapping::save_map((dir / "map.mls").string(), flat_map(100, 100, [](int, int) { return 0.0f; }));
  const std::vector<Eigen::Vector3d> poses = fixture_poses();
  data::Trajectory est, truth;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Isometry3d T =
        Eigen::Translation3d(poses[i]) *
        Eigen::AngleAxisd(0.5 * static_cast<double>(i), Eigen::Vector3d::UnitZ());
    est.poses.push_back(data::StampedPose::from(static_cast<double>(i), T));
    truth.poses.push_back(
        data::StampedPose::from(static_cast<double>(i), Eigen::Translation3d(0.05, -0.05, 0) * T));
  }
  if (files.trajectory) data::write_tum((dir / "trajectory.tum").string(), est);
  if (files.ground_truth) data::write_tum((dir / "ground_truth.tum").string(), truth);
  if (files.decisions) {
    data::write_file_atomically((dir / "decisions.csv").string(),
                                "decision,scan,x,y,z,gain,cost,utility,candidates,seconds,planner\n"
                                "0,0,5,5,0,120.5,4.24,0.93,50,0.25,lazyprmstar\n"
                                "1,1,8,3,0,80.25,3.61,0.71,42,0.19,lazyprmstar\n");
  }
  if (files.paths) {
    data::write_file_atomically(
        (dir / "paths.json").string(),
        R"({"paths":[{"decision":0,"waypoints":[[2,2,0],[3.5,3.5,0],[5,5,0]]},)"
        R"({"decision":1,"waypoints":[[5,5,0],[8,3,0]]}]})");
  }
  if (files.metrics) {
    data::write_file_atomically((dir / "metrics.csv").string(),
                                "time,distance,scans,viewpoints,patches,coverage\n"
                                "0,0,1,0,4000,0.4\n10,4.24,2,1,7000,0.7\n20,7.85,3,2,10000,1\n");
  }
  if (files.graph) {
    estimation::PoseGraph g;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      g.nodes.push_back({static_cast<int>(i), est.poses[i].T_world_body()});
      if (i > 0) {
        estimation::PoseGraphEdge e;
        e.from = i - 1;
        e.to = i;
        e.T_from_to = est.poses[i - 1].T_world_body().inverse() * est.poses[i].T_world_body();
        e.information *= 100.0;
        g.edges.push_back(e);
      }
    }
    estimation::write_g2o((dir / "graph.g2o").string(), g);
  }
}

}  // namespace strata::viewer::test
