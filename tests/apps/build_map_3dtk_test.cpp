// build-map on the real 3DTK scans with their initial poses perturbed by about 20 cm and 4
// degrees: the corrected trajectory recovers the slam6d 2009 frames (the reference registration,
// see the data folder's SOURCE.md) within 3 cm and 1 degree, relative to scan 0.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <strata/data/threedtk_reader.hpp>
#include <strata/data/trajectory.hpp>

#include "build_map/build_map_run.hpp"
#include "test_support.hpp"

namespace strata::apps {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

// (cm, cm, cm, deg, deg, deg) added to the .pose of scans 1 and 2 (3DTK frame: x right, y up, z
// forward; scan 0 is the reference frame): 20 cm, mostly across the ground, and 4 degrees,
// mostly about the vertical (y).
constexpr double kPerturbation[3][6] = {
    {0, 0, 0, 0, 0, 0}, {14.1, -3.0, 14.2, 1.5, 3.5, -1.2}, {-15.8, 3.0, -12.3, -1.5, -3.5, 1.2}};

std::pair<double, double> difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Isometry3d d = a.inverse() * b;
  return {d.translation().norm(), Eigen::AngleAxisd(d.linear()).angle()};
}

// The three scans with perturbed .pose files in a fresh folder.
fs::path perturbed_copy(const fs::path& data, const fs::path& dir) {
  const fs::path scans = dir / "scans";
  fs::create_directories(scans);
  for (int i = 0; i < 3; ++i) {
    fs::copy_file(data / data::threedtk_file_name(i, "3d"),
                  scans / data::threedtk_file_name(i, "3d"));
    std::ifstream in(data / data::threedtk_file_name(i, "pose"));
    double v[6];
    for (double& x : v) in >> x;
    std::ofstream out(scans / data::threedtk_file_name(i, "pose"));
    out.precision(17);
    for (int k = 0; k < 6; ++k)
      out << v[k] + kPerturbation[i][k] << (k == 2 || k == 5 ? "\n" : " ");
  }
  return scans;
}

TEST(BuildMap3dtk, PerturbedInitialPosesRecoverTheSlam6dFrames) {
  const auto data = test::shared_data("3dtk_dat_three_scans");
  if (!data) GTEST_SKIP() << test::missing_data_message("3dtk_dat_three_scans");
  const fs::path dir = test::temp_dir("build_map_3dtk");
  BuildMapOptions o;
  o.format = data::SourceFormat::threedtk;
  o.source_dir = perturbed_copy(*data, dir).string();
  o.out = (dir / "out").string();
  o.progress = false;
  const BuildMapResult r = run_build_map(o);
  EXPECT_FALSE(r.config.pipeline.use_mcl);  // 3DTK gives sensor poses only
  EXPECT_EQ(r.counts.registered, 2u);

  const data::Trajectory t = data::read_tum((dir / "out" / "trajectory.tum").string());
  ASSERT_EQ(t.poses.size(), 3u);
  std::vector<Eigen::Isometry3d> frames, guess;
  for (int i = 0; i < 3; ++i) {
    frames.push_back(data::read_3dtk_last_frame(
        (fs::path(*data) / "slam6d_2009_frames" / data::threedtk_file_name(i, "frames")).string()));
    guess.push_back(data::read_3dtk_pose(
        (fs::path(o.source_dir) / data::threedtk_file_name(i, "pose")).string()));
  }
  for (int i = 1; i < 3; ++i) {
    const Eigen::Isometry3d reference = frames[0].inverse() * frames[static_cast<std::size_t>(i)];
    const auto [t0, r0] =
        difference(reference, guess[0].inverse() * guess[static_cast<std::size_t>(i)]);
    const auto [dt, dr] =
        difference(reference, t.poses[0].T_world_body().inverse() *
                                  t.poses[static_cast<std::size_t>(i)].T_world_body());
    std::printf("scan %d: guess %.1f cm %.2f deg off the slam6d frames, result %.2f cm %.3f deg\n",
                i, 100 * t0, r0 / kDeg, 100 * dt, dr / kDeg);
    EXPECT_GT(t0, 0.15);  // the perturbation is real
    EXPECT_GT(r0, 3.0 * kDeg);
    EXPECT_LT(dt, 0.03) << "scan " << i;
    EXPECT_LT(dr, 1.0 * kDeg) << "scan " << i;
  }
}

}  // namespace
}  // namespace strata::apps
