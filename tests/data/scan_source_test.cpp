// The common part of the scan sources: the limits check and the factory build-map calls.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <strata/data/atomic_file.hpp>
#include <strata/data/pcd_io.hpp>
#include <strata/data/scan_log.hpp>
#include <strata/data/scan_source.hpp>
#include <strata/data/trajectory.hpp>

#include "data/source_test_support.hpp"
#include "test_support.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;
using test_sources::contains;
using test_sources::error_of;

SensorLimits limits(double min_range, double max_range, std::optional<double> sigma = {}) {
  return SensorLimits{min_range, max_range, sigma};
}

TEST(SensorLimits, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_EQ(validate(SensorLimits{}), "");
  EXPECT_EQ(validate(ThreeDtkSourceOptions{}.sensor), "");
  EXPECT_TRUE(contains(validate(limits(-1.0, 10.0)), "min_range"));
  EXPECT_TRUE(contains(validate(limits(2.0, 2.0)), "max_range"));
  EXPECT_TRUE(contains(validate(limits(0.0, NAN)), "max_range"));
  EXPECT_TRUE(contains(validate(limits(0.0, 10.0, -0.01)), "range_sigma"));
  EXPECT_EQ(validate(limits(0.0, 10.0, 0.0)), "");  // a noise-free simulation
}

TEST(ScanSourceFactory, OpensEachFormat) {
  const fs::path root = test::temp_dir("source_factory");
  // One fixture per format, one scan each.
  ScanLog log;
  add_scan(log, {{1, 0, 0}}, 0.0, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  write_scan_log((root / "log").string(), log);
  fs::create_directories(root / "3dtk");
  write_file_atomically((root / "3dtk" / "scan000.3d").string(), "0 0 100\n");
  write_file_atomically((root / "3dtk" / "scan000.pose").string(), "0 0 0\n0 0 0\n");
  fs::create_directories(root / "kitti" / "velodyne");
  const float xyz[3] = {1, 0, 0};
  std::string bin(12, '\0');
  std::memcpy(bin.data(), xyz, 12);
  write_file_atomically((root / "kitti" / "velodyne" / "000000.bin").string(), bin);
  write_file_atomically((root / "kitti" / "poses.txt").string(), "1 0 0 0 0 1 0 0 0 0 1 0\n");
  write_file_atomically((root / "kitti" / "calib.txt").string(), "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n");
  fs::create_directories(root / "pcd");
  write_pcd((root / "pcd" / "a.pcd").string(), {{1, 0, 0}});
  write_tum((root / "traj.tum").string(), log.odometry);

  ScanSourceOptions o;
  for (SourceFormat f : {SourceFormat::scan_log, SourceFormat::threedtk, SourceFormat::kitti,
                         SourceFormat::pcd_folder}) {
    o.format = f;
    o.trajectory = f == SourceFormat::pcd_folder ? (root / "traj.tum").string() : "";
    const std::string sub = f == SourceFormat::scan_log     ? "log"
                            : f == SourceFormat::pcd_folder ? "pcd"
                                                            : to_string(f);
    const auto source = open_scan_source((root / sub).string(), o);
    EXPECT_EQ(source->info().format, f) << to_string(f);
    EXPECT_EQ(source->info().dir, (root / sub).string());
    ASSERT_EQ(source->size(), 1u);
    const SourceScan s = source->read(0);
    ASSERT_EQ(s.scan.points.size(), 1u);
    EXPECT_TRUE(s.scan.points[0].isApprox(Eigen::Vector3f(1, 0, 0))) << to_string(f);
  }
}

TEST(ScanSourceFactory, TrajectoryOnlyWithAPcdFolder) {
  ScanSourceOptions o;
  o.format = SourceFormat::pcd_folder;
  EXPECT_TRUE(contains(error_of([&] { open_scan_source("/tmp", o); }), "needs a TUM trajectory"));
  o.format = SourceFormat::threedtk;
  o.trajectory = "t.tum";
  EXPECT_TRUE(contains(error_of([&] { open_scan_source("/tmp", o); }), "not with format 3dtk"));
  EXPECT_THROW(open_scan_source("/tmp", o), std::invalid_argument);
}

}  // namespace
}  // namespace strata::data
