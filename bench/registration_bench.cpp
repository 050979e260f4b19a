// Registration benchmark: strata's registration (PCL ICP coarse stage + Ceres point-to-plane
// refinement) against PCL's GICP and ICP at their defaults, and GICP with strata's correspondence
// distance, on the same downsampled real pairs and the same initial guesses, with every error
// against each pair's reference. Single-threaded (one core each); every method runs --repeat
// times and is compared by its median. Prints a table and writes JSON.
// Usage: registration_bench [--data DIR] [--repeat N] [--json FILE]

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/data/kitti_reader.hpp>
#include <strata/data/pcd_io.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <strata/data/vtk_reader.hpp>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/register_scans.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bench_flags.hpp"
#include "bench_threads.hpp"
#include "bench_timer.hpp"

namespace {

using namespace strata;
using Points = std::vector<Eigen::Vector3f>;

struct Pair {
  Pair(std::string n, Points s, Points t)
      : name(std::move(n)), source(std::move(s)), target(std::move(t)) {}
  std::string name;
  Points source, target;
  Eigen::Isometry3d T_init = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_ref = Eigen::Isometry3d::Identity();
  estimation::RegistrationParams params;  // strata's settings for this pair
};

Points prepared(const Points& p, double voxel, double lo = 0.0, double hi = 1e9) {
  estimation::PreprocessParams pp;
  pp.min_range = lo;
  pp.max_range = hi;
  pp.voxel_size = voxel;
  return estimation::preprocess(p, pp).points;
}

Eigen::Isometry3d iso(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(m.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

Eigen::Isometry3d read_matrix4(const std::string& path) {
  std::ifstream in(path);
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) in >> m(i / 4, i % 4);
  if (!in) throw std::runtime_error("cannot read a 4x4 matrix from " + path);
  return iso(m);
}

// The pairs of the registration tests, with the same preprocessing and guesses.
std::vector<Pair> load_pairs(const std::string& root) {
  std::vector<Pair> pairs;
  const auto has = [&](const char* d) { return std::filesystem::is_directory(root + "/" + d); };
  if (has("fast_gicp_scan_pair")) {
    const std::string d = root + "/fast_gicp_scan_pair";
    Pair p{"fast_gicp", prepared(data::read_pcd(d + "/251371071.pcd").points, 0.25),
           prepared(data::read_pcd(d + "/251370668.pcd").points, 0.25)};
    p.T_ref = read_matrix4(d + "/relative.txt");
    pairs.push_back(std::move(p));
  }
  if (has("kitti00_frames_000000_000001")) {
    const std::string d = root + "/kitti00_frames_000000_000001";
    Pair p{"kitti00_0_1", prepared(data::read_kitti_bin(d + "/000001.bin"), 0.3, 2.0, 60.0),
           prepared(data::read_kitti_bin(d + "/000000.bin"), 0.3, 2.0, 60.0)};
    Eigen::Matrix4d m;
    m << 0.9999968, -0.0020607, -0.0011729, 0.8587676, 0.0020613, 0.9999980, 0.0005118, 0.0465165,
        0.0011718, -0.0005143, 0.9999991, 0.0222404, 0, 0, 0, 1;
    p.T_ref = iso(m);
    pairs.push_back(std::move(p));
  }
  if (has("libpointmatcher_three_scans")) {
    const std::string d = root + "/libpointmatcher_three_scans";
    Pair p{"libpointmatcher_1_0", prepared(data::read_vtk_points(d + "/cloud.00001.vtk"), 0.2),
           prepared(data::read_vtk_points(d + "/cloud.00000.vtk"), 0.2)};
    p.T_ref =
        read_matrix4(d + "/icp_reference_transforms/defaultIdentityDataPointsFilter.ref_trans");
    pairs.push_back(std::move(p));
  }
  if (has("3dtk_dat_three_scans")) {
    const std::string d = root + "/3dtk_dat_three_scans";
    const std::string frames = d + "/slam6d_2009_frames";
    using data::ThreeDtkPoseSource;
    const data::Scan s0 = data::read_3dtk_scan(d, 0, ThreeDtkPoseSource::last_frame, frames);
    const double lo = data::kThreeDtkMinRange, hi = data::kThreeDtkMaxRange - 0.5;
    for (int i : {1, 2}) {
      const data::Scan si = data::read_3dtk_scan(d, i, ThreeDtkPoseSource::last_frame, frames);
      Pair p{"3dtk_" + std::to_string(i) + "_0", prepared(si.points, 0.03, lo, hi),
             prepared(s0.points, 0.03, lo, hi)};
      p.T_ref = s0.T_world_sensor.inverse() * si.T_world_sensor;
      p.T_init = s0.T_world_sensor.inverse() * data::read_3dtk_scan(d, i).T_world_sensor;
      p.params.refine.loss_scale = 0.05;
      pairs.push_back(std::move(p));
    }
  }
  return pairs;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const Points& points) {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return c;
}

// A peer's run on one pair: its estimate and whether it reported convergence.
struct PeerResult {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  bool converged = false;
};

template <typename Registration>
PeerResult run_pcl(Registration& reg, const Pair& pair) {
  reg.setInputSource(to_pcl(pair.source));
  reg.setInputTarget(to_pcl(pair.target));
  pcl::PointCloud<pcl::PointXYZ> aligned;
  reg.align(aligned, pair.T_init.matrix().cast<float>());
  return {iso(reg.getFinalTransformation().template cast<double>()), reg.hasConverged()};
}

// The peers, each from the same clouds and initial guess. PCL's documented defaults first; a row
// that changes a setting says which in its name.
struct Peer {
  const char* name;
  PeerResult (*run)(const Pair&);
};

const Peer kPeers[] = {
    // GICP's defaults: 5 m correspondence distance, 200 iterations, epsilon 5e-4.
    {"PCL GICP (defaults)",
     [](const Pair& pair) {
       pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
       return run_pcl(gicp, pair);
     }},
    // Tuned: the correspondence distance narrowed to strata's refinement distance (1 m).
    {"PCL GICP (max corr. 1 m)",
     [](const Pair& pair) {
       pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
       gicp.setMaxCorrespondenceDistance(pair.params.refine.max_correspondence_distance);
       return run_pcl(gicp, pair);
     }},
    // ICP's defaults: no correspondence distance limit, 10 iterations.
    {"PCL ICP (defaults)",
     [](const Pair& pair) {
       pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
       return run_pcl(icp, pair);
     }},
};

nlohmann::json errors(const Eigen::Isometry3d& T_ref, const Eigen::Isometry3d& T) {
  const Eigen::Isometry3d d = T_ref.inverse() * T;
  return {{"translation_m", d.translation().norm()},
          {"rotation_deg", Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI}};
}

}  // namespace

// estimation_bench includes this file with STRATA_BENCH_ENTRY renamed, to run it in one go.
#ifndef STRATA_BENCH_ENTRY
#define STRATA_BENCH_ENTRY main
#endif
int STRATA_BENCH_ENTRY(int argc, char** argv) {
  const strata::bench::Flags flags(argc, argv,
                                   {{"--data", strata::bench::default_data_dir()},
                                    {"--repeat", "3"},
                                    {"--json", "registration_bench.json"}});
  if (!flags.ok()) {
    std::cerr << flags.usage("registration_bench") << "\n";
    return 2;
  }
  const std::string data_dir = flags.text("--data"), json_path = flags.text("--json");
  const int repeat = std::max(1, flags.integer("--repeat"));
  const std::vector<Pair> pairs = load_pairs(data_dir);
  if (pairs.empty()) {
    std::cerr << "registration_bench: no registration pairs under " << data_dir
              << " (set STRATA_DATA_DIR)\n";
    return 1;
  }
  nlohmann::json report;
  report["data_dir"] = data_dir;
  report["repeat"] = repeat;
  report["statistic"] = "median";
  // strata: Ceres with one thread and its own kd-tree; the coarse stage's PCL ICP and the peers
  // search with KdTreeFLANN, whose FLANN search parameters default to one core.
  report["threads"] = {{"strata", 1}, {"pcl", 1}, {"openmp", bench::openmp_text()}};
  report["pairs"] = nlohmann::json::array();
  std::printf("registration benchmark: every method %d runs per pair, median time\n", repeat);
  std::printf("threads: strata 1 (Ceres num_threads 1), PCL 1 (FLANN search cores 1; %s)\n\n",
              bench::openmp_text().c_str());
  std::printf("%-20s %13s | %-25s %8s %8s %8s %8s %7s %-10s %7s %7s %5s\n", "pair", "source/target",
              "method", "median s", "best s", "cpu s", "err m", "err deg", "status", "strata",
              "by cpu", "cores");
  for (const Pair& pair : pairs) {
    estimation::RegistrationResult ours;
    const bench::Timing t_ours = bench::time_it(
        repeat, [] {},
        [&] {
          ours = estimation::register_scans(pair.source, pair.target, pair.T_init, pair.params);
        });
    const nlohmann::json e_ours = errors(pair.T_ref, ours.T_target_source);
    char sizes[32];
    std::snprintf(sizes, sizeof sizes, "%zu/%zu", pair.source.size(), pair.target.size());
    auto row = [&](const char* method, const bench::Timing& t, const nlohmann::json& e,
                   const std::string& status) {
      std::printf("%-20s %13s | %-25s %8.3f %8.3f %8.3f %8.4f %7.3f %-10s %6.1fx %6.1fx %5.2f\n",
                  pair.name.c_str(), sizes, method, t.median_s, t.best_s, t.cpu_median_s,
                  e["translation_m"].get<double>(), e["rotation_deg"].get<double>(), status.c_str(),
                  t.median_s / t_ours.median_s, t.cpu_median_s / t_ours.cpu_median_s,
                  t.cpu_per_wall);
    };
    row("strata", t_ours, e_ours, estimation::to_string(ours.status));
    nlohmann::json peers = nlohmann::json::array();
    for (const Peer& peer : kPeers) {
      PeerResult r;
      const bench::Timing t = bench::time_it(
          repeat, [] {}, [&] { r = peer.run(pair); });
      const nlohmann::json e = errors(pair.T_ref, r.T);
      row(peer.name, t, e, r.converged ? "converged" : "not conv.");
      peers.push_back({{"method", peer.name},
                       {"median_s", t.median_s},
                       {"best_s", t.best_s},
                       {"cpu_per_wall", t.cpu_per_wall},
                       {"cpu_median_s", t.cpu_median_s},
                       {"converged", r.converged},
                       {"error", e},
                       {"speedup", t.median_s / t_ours.median_s},
                       {"speedup_by_cpu", t.cpu_median_s / t_ours.cpu_median_s}});
    }
    report["pairs"].push_back({{"pair", pair.name},
                               {"source_points", pair.source.size()},
                               {"target_points", pair.target.size()},
                               {"strata",
                                {{"median_s", t_ours.median_s},
                                 {"best_s", t_ours.best_s},
                                 {"cpu_per_wall", t_ours.cpu_per_wall},
                                 {"cpu_median_s", t_ours.cpu_median_s},
                                 {"status", estimation::to_string(ours.status)},
                                 {"reason", ours.reason},
                                 {"inlier_ratio", ours.inlier_ratio},
                                 {"fitness", ours.fitness},
                                 {"error", e_ours}}},
                               {"peers", peers}});
  }
  std::printf(
      "\n\"strata\": the method's median time over strata's (strata's speed-up); \"by cpu\": "
      "the same by median CPU time; cpu s: median CPU time; cores: CPU / wall time\n");
  strata::data::write_file_atomically(json_path, report.dump(2) + "\n");
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
