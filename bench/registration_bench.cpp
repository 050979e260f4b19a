// Registration benchmark: strata's registration (PCL ICP coarse stage + Ceres point-to-plane
// refinement) against PCL's GICP (pcl::GeneralizedIterativeClosestPoint) on the same
// downsampled real pairs and the same initial guesses, with both errors against each pair's
// reference. Single-threaded (one core each). Prints a table and writes JSON.
// Usage: registration_bench [--data DIR] [--repeat N] [--json FILE]

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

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

// PCL GICP with its defaults except the correspondence distance, which is strata's (1 m).
Eigen::Isometry3d pcl_gicp(const Pair& pair, bool& converged) {
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
  gicp.setInputSource(to_pcl(pair.source));
  gicp.setInputTarget(to_pcl(pair.target));
  gicp.setMaxCorrespondenceDistance(pair.params.refine.max_correspondence_distance);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  gicp.align(aligned, pair.T_init.matrix().cast<float>());
  converged = gicp.hasConverged();
  return iso(gicp.getFinalTransformation().cast<double>());
}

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
                           {{"--data", strata::bench::default_data_dir()}, {"--repeat", "3"},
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
  report["pairs"] = nlohmann::json::array();
  std::printf("%-20s %7s %7s | %9s %8s %7s %-9s | %9s %8s %7s | %6s\n", "pair", "source", "target",
              "strata s", "err m", "err deg", "status", "gicp s", "err m", "err deg", "speedup");
  for (const Pair& pair : pairs) {
    estimation::RegistrationResult ours;
    const bench::Timing t_ours = bench::time_it(
        repeat, [] {},
        [&] {
          ours = estimation::register_scans(pair.source, pair.target, pair.T_init, pair.params);
        });
    Eigen::Isometry3d T_gicp;
    bool gicp_converged = false;
    const bench::Timing t_gicp = bench::time_it(
        repeat, [] {}, [&] { T_gicp = pcl_gicp(pair, gicp_converged); });
    const nlohmann::json e_ours = errors(pair.T_ref, ours.T_target_source);
    const nlohmann::json e_gicp = errors(pair.T_ref, T_gicp);
    const double speedup = t_gicp.median_s / t_ours.median_s;
    std::printf("%-20s %7zu %7zu | %9.3f %8.4f %7.3f %-9s | %9.3f %8.4f %7.3f | %6.1fx\n",
                pair.name.c_str(), pair.source.size(), pair.target.size(), t_ours.median_s,
                e_ours["translation_m"].get<double>(), e_ours["rotation_deg"].get<double>(),
                estimation::to_string(ours.status), t_gicp.median_s,
                e_gicp["translation_m"].get<double>(), e_gicp["rotation_deg"].get<double>(),
                speedup);
    report["pairs"].push_back({{"pair", pair.name},
                               {"source_points", pair.source.size()},
                               {"target_points", pair.target.size()},
                               {"strata",
                                {{"median_s", t_ours.median_s},
                                 {"best_s", t_ours.best_s},
                                 {"status", estimation::to_string(ours.status)},
                                 {"reason", ours.reason},
                                 {"inlier_ratio", ours.inlier_ratio},
                                 {"fitness", ours.fitness},
                                 {"error", e_ours}}},
                               {"pcl_gicp",
                                {{"median_s", t_gicp.median_s},
                                 {"best_s", t_gicp.best_s},
                                 {"converged", gicp_converged},
                                 {"error", e_gicp}}},
                               {"speedup", speedup}});
  }
  strata::data::write_file_atomically(json_path, report.dump(2) + "\n");
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
