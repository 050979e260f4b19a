// open_pcd_folder: PCD files sorted by name with one TUM pose each, as T_world_sensor or as
// T_world_base with a fixed mount; pose counts and bad lines named by file and line.

#include <gtest/gtest.h>

#include <filesystem>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/pcd_io.hpp>
#include <strata/data/scan_source.hpp>
#include <strata/data/trajectory.hpp>

#include "data/source_test_support.hpp"
#include "test_support.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;
using test_sources::contains;
using test_sources::error_of;
using test_sources::expect_pose_near;
using test_sources::pose;

const Eigen::Isometry3d kPoses[] = {pose(0, 0, 0), pose(1, 0, 0, 0.2), pose(2, 1, 0.1, 0.4)};

class PcdFolderSource : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::temp_dir("pcd_source");
    dir_ = root_ / "scans";
    fs::create_directories(dir_);
    for (int i : {2, 0, 1}) {  // written out of order: the order is the names'
      const float v = static_cast<float>(i);
      write_pcd((dir_ / ("scan_" + std::to_string(i) + ".pcd")).string(), {{v, v, v}});
    }
    write_file_atomically((dir_ / "notes.txt").string(), "not a scan\n");
    Trajectory t;
    for (int i = 0; i < 3; ++i) t.poses.push_back(StampedPose::from(10.0 + i, kPoses[i]));
    traj_ = (root_ / "traj.tum").string();
    write_tum(traj_, t);  // a comment line, then poses on lines 2 to 4
  }
  fs::path root_, dir_;
  std::string traj_;
};

TEST_F(PcdFolderSource, ScansSortedByNameWithTheirPoses) {
  const auto source = open_pcd_folder(dir_.string(), traj_);
  ASSERT_EQ(source->size(), 3u);
  EXPECT_EQ(source->info().format, SourceFormat::pcd_folder);
  EXPECT_FALSE(source->info().has_ground_truth);
  for (std::size_t i = 0; i < 3; ++i) {
    const SourceScan s = source->read(i);
    EXPECT_EQ(s.name, "scan_" + std::to_string(i) + ".pcd");
    const float v = static_cast<float>(i);
    EXPECT_EQ(s.scan.points, (std::vector<Eigen::Vector3f>{{v, v, v}}));
    EXPECT_EQ(s.scan.stamp, 10.0 + static_cast<double>(i));
    expect_pose_near(s.scan.T_world_sensor, kPoses[i], 1e-12, 1e-12);
    EXPECT_TRUE(s.T_base_sensor.isApprox(Eigen::Isometry3d::Identity(), 0.0));
  }
}

TEST_F(PcdFolderSource, BaseTrajectoryWithAFixedMount) {
  PcdFolderSourceOptions o;
  o.T_base_sensor = pose(0.2, 0, 0.6, 0.5, {0, 1, 0});
  o.sensor.max_range = 25.0;
  o.sensor.range_sigma = 0.03;
  const auto source = open_pcd_folder(dir_.string(), traj_, o);
  EXPECT_EQ(source->info().sensor.max_range, 25.0);
  EXPECT_EQ(source->info().sensor.range_sigma, 0.03);
  const SourceScan s = source->read(2);
  expect_pose_near(s.T_odom_base, kPoses[2], 1e-12, 1e-12);
  EXPECT_EQ(s.T_base_sensor.matrix(), o.T_base_sensor->matrix());
  expect_pose_near(s.scan.T_world_sensor, kPoses[2] * *o.T_base_sensor, 1e-12, 1e-12);
}

TEST_F(PcdFolderSource, PoseCountsAndBadLinesNameFileAndLine) {
  write_file_atomically(traj_, "# stamp tx ty tz qx qy qz qw\n0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n");
  EXPECT_TRUE(contains(error_of([&] { open_pcd_folder(dir_.string(), traj_); }),
                       "traj.tum:3: ends after 2 poses, but 3 are needed (no pose for scan_2.pcd"));
  write_file_atomically(traj_,
                        "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n3 0 0 0 0 0 0 1\n");
  EXPECT_TRUE(contains(error_of([&] { open_pcd_folder(dir_.string(), traj_); }),
                       "traj.tum:4: 4 poses for 3 scans"));
  write_file_atomically(traj_, "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n2 0 0 zero 0 0 0 1\n");
  EXPECT_TRUE(contains(error_of([&] { open_pcd_folder(dir_.string(), traj_); }),
                       "traj.tum:3: not a number"));
  EXPECT_TRUE(contains(error_of([&] { open_pcd_folder(dir_.string(), traj_ + ".missing"); }),
                       "traj.tum.missing: no such trajectory file"));
}

TEST_F(PcdFolderSource, ReadsLazilyAndNamesAMissingOrCorruptScan) {
  write_file_atomically((dir_ / "scan_1.pcd").string(), "VERSION .7\nFIELDS x y z\n");
  const auto source = open_pcd_folder(dir_.string(), traj_);  // opening parses no scan
  EXPECT_EQ(source->read(0).scan.points.size(), 1u);
  EXPECT_TRUE(contains(error_of([&] { source->read(1); }), "scan_1.pcd"));
  EXPECT_THROW(source->read(1), ParseError);
  fs::remove(dir_ / "scan_2.pcd");
  EXPECT_TRUE(contains(error_of([&] { source->read(2); }), "scan_2.pcd: missing scan"));
}

TEST_F(PcdFolderSource, EmptyFolderAndBadOptionsAreErrors) {
  const fs::path empty = root_ / "empty";
  fs::create_directories(empty);
  EXPECT_TRUE(contains(error_of([&] { open_pcd_folder(empty.string(), traj_); }),
                       empty.string() + ": no .pcd files"));
  EXPECT_TRUE(contains(error_of([&] { open_pcd_folder((root_ / "nowhere").string(), traj_); }),
                       "nowhere: no such folder"));
  PcdFolderSourceOptions o;
  o.T_base_sensor = Eigen::Isometry3d::Identity();
  o.T_base_sensor->linear() *= 2.0;
  EXPECT_THROW(open_pcd_folder(dir_.string(), traj_, o), std::invalid_argument);
  o.T_base_sensor.reset();
  o.sensor.range_sigma = -0.1;
  EXPECT_TRUE(contains(error_of([&] { open_pcd_folder(dir_.string(), traj_, o); }),
                       "open_pcd_folder: range_sigma must be finite and >= 0"));
}

}  // namespace
}  // namespace strata::data
