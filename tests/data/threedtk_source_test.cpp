// open_3dtk_folder: scans in index order posed by .pose (or the last .frames line), 3DTK's range
// limits by default, a missing pose at open and a corrupt scan at read named by file.

#include <gtest/gtest.h>

#include <filesystem>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/scan_source.hpp>
#include <strata/data/threedtk_reader.hpp>

#include "data/source_test_support.hpp"
#include "test_support.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;
using test_sources::contains;
using test_sources::error_of;
using test_sources::expect_pose_near;

constexpr char kIdentityFrame[] = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 2\n";

// scan000 and scan002 (3DTK numbers need not be contiguous), .pose files and .frames in frames/.
class ThreeDtkSource : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("3dtk_source");
    fs::create_directories(dir_ / "frames");
    write("scan000.3d", "100 0 0\n0 0 200\n");
    write("scan000.pose", "0 0 0\n0 0 0\n");
    write("scan002.3d", "0 50 0 7\n");  // a reflectance column is allowed
    write("scan002.pose", "10 0 100\n0 90 0\n");
    write("frames/scan000.frames", kIdentityFrame);
    // Two registration steps; the last one (translation 0 0 150 cm, column-major) counts.
    write("frames/scan002.frames",
          std::string(kIdentityFrame) + "1 0 0 0 0 1 0 0 0 0 1 0 0 0 150 1 1\n");
  }
  void write(const std::string& name, const std::string& text) {
    write_file_atomically((dir_ / name).string(), text);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(ThreeDtkSource, ScansInIndexOrderPosedByTheirPoseFiles) {
  const auto source = open_3dtk_folder(dir_.string());
  ASSERT_EQ(source->size(), 2u);
  EXPECT_EQ(source->info().format, SourceFormat::threedtk);
  EXPECT_EQ(source->info().sensor.min_range, kThreeDtkMinRange);
  EXPECT_EQ(source->info().sensor.max_range, kThreeDtkMaxRange);
  EXPECT_FALSE(source->info().has_ground_truth);
  const SourceScan s = source->read(1);
  EXPECT_EQ(s.name, "scan002.3d");
  EXPECT_EQ(s.scan.stamp, 2.0);
  EXPECT_EQ(s.scan.points, read_3dtk_points(path("scan002.3d")));
  EXPECT_TRUE(s.scan.points[0].isApprox(Eigen::Vector3f(0, 0, 0.5f)));  // 3DTK up is our z
  EXPECT_EQ(s.T_odom_base.matrix(), read_3dtk_pose(path("scan002.pose")).matrix());
  EXPECT_EQ(s.scan.T_world_sensor.matrix(), s.T_odom_base.matrix());
  EXPECT_TRUE(s.T_base_sensor.isApprox(Eigen::Isometry3d::Identity(), 0.0));
  EXPECT_FALSE(s.T_world_base_true);
  EXPECT_EQ(source->read(0).scan.points.size(), 2u);
}

TEST_F(ThreeDtkSource, FramesOptionTakesTheLastLine) {
  ThreeDtkSourceOptions o;
  o.poses = ThreeDtkPoseSource::last_frame;
  o.frames_dir = path("frames");
  o.sensor.max_range = 10.0;
  const auto source = open_3dtk_folder(dir_.string(), o);
  EXPECT_EQ(source->info().sensor.max_range, 10.0);
  const SourceScan s = source->read(1);
  expect_pose_near(s.T_odom_base, test_sources::pose(1.5, 0, 0), 1e-12, 1e-12);
  EXPECT_EQ(s.T_odom_base.matrix(), read_3dtk_last_frame(path("frames/scan002.frames")).matrix());
  // Without frames_dir the .frames files are looked for beside the scans.
  o.frames_dir.clear();
  EXPECT_TRUE(contains(error_of([&] { open_3dtk_folder(dir_.string(), o); }),
                       path("scan000.frames") + ": missing"));
}

TEST_F(ThreeDtkSource, MissingPoseIsAnOpenErrorNamingTheFile) {
  fs::remove(dir_ / "scan002.pose");
  const std::string e = error_of([&] { open_3dtk_folder(dir_.string()); });
  EXPECT_TRUE(contains(e, path("scan002.pose") + ": missing"));
  write("scan002.pose", "10 0 100\n0 ninety 0\n");
  EXPECT_TRUE(contains(error_of([&] { open_3dtk_folder(dir_.string()); }), "scan002.pose:2:"));
}

TEST_F(ThreeDtkSource, CorruptOrMissingScanIsAReadErrorNamingFileAndLine) {
  write("scan002.3d", "1 2 3\n4 5\n");
  const auto source = open_3dtk_folder(dir_.string());
  EXPECT_EQ(source->read(0).scan.points.size(), 2u);
  EXPECT_TRUE(contains(error_of([&] { source->read(1); }), "scan002.3d:2:"));
  fs::remove(dir_ / "scan002.3d");
  EXPECT_TRUE(contains(error_of([&] { source->read(1); }), "scan002.3d: missing scan"));
  EXPECT_THROW(source->read(1), ParseError);
}

TEST_F(ThreeDtkSource, FolderWithoutScansAndBadOptionsAreErrors) {
  const fs::path empty = dir_ / "frames";  // .frames files but no .3d
  EXPECT_TRUE(contains(error_of([&] { open_3dtk_folder(empty.string()); }),
                       empty.string() + ": no scanNNN.3d files"));
  EXPECT_THROW(open_3dtk_folder((dir_ / "nowhere").string()), ParseError);
  ThreeDtkSourceOptions o;
  o.sensor.min_range = 40.0;  // beyond max_range
  EXPECT_TRUE(contains(error_of([&] { open_3dtk_folder(dir_.string(), o); }),
                       "open_3dtk_folder: max_range must exceed min_range"));
}

class ThreeDtkSourceRealData : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::shared_data("3dtk_dat_three_scans");
    if (!dir_) GTEST_SKIP() << test::missing_data_message("3dtk_dat_three_scans");
  }
  std::optional<std::string> dir_;
};

// SOURCE.md's table, converted to our frame: x = z_3dtk, y = -x_3dtk, z = y_3dtk, cm to m.
Eigen::Vector3d ours(double x_cm, double y_cm, double z_cm) {
  return Eigen::Vector3d(z_cm, -x_cm, y_cm) / 100.0;
}

TEST_F(ThreeDtkSourceRealData, ThreeScansPosedByThePoseFiles) {
  const auto source = open_3dtk_folder(*dir_);
  ASSERT_EQ(source->size(), 3u);
  const Eigen::Vector3d expected[] = {ours(0, 0, 0), ours(-3.10605, -7.50803, 156.917),
                                      ours(-7.99848, -15.3529, 337.973)};
  for (std::size_t i = 0; i < 3; ++i) {
    const SourceScan s = source->read(i);
    EXPECT_EQ(s.scan.points.size(), 81360u);
    EXPECT_LT((s.scan.T_world_sensor.translation() - expected[i]).norm(), 1e-9) << "scan " << i;
    const std::string pose_file = *dir_ + "/" + threedtk_file_name(static_cast<int>(i), "pose");
    EXPECT_EQ(s.scan.T_world_sensor.matrix(), read_3dtk_pose(pose_file).matrix());
  }
}

TEST_F(ThreeDtkSourceRealData, FramesOptionGivesTheSlam6dResult) {
  ThreeDtkSourceOptions o;
  o.poses = ThreeDtkPoseSource::last_frame;
  o.frames_dir = *dir_ + "/slam6d_2009_frames";
  const auto source = open_3dtk_folder(*dir_, o);
  ASSERT_EQ(source->size(), 3u);
  expect_pose_near(source->read(0).T_odom_base, Eigen::Isometry3d::Identity(), 1e-12, 1e-12);
  EXPECT_LT((source->read(1).T_odom_base.translation() - ours(-3.6331, -9.08315, 156.796)).norm(),
            1e-9);
  EXPECT_LT((source->read(2).T_odom_base.translation() - ours(-8.05008, -15.6539, 337.786)).norm(),
            1e-9);
  // SOURCE.md: slam6d moved scan 1 by 1.67 cm and 0.71 degrees from its .pose.
  const auto initial = open_3dtk_folder(*dir_);
  const Eigen::Isometry3d a = initial->read(1).T_odom_base, b = source->read(1).T_odom_base;
  EXPECT_NEAR((a.translation() - b.translation()).norm(), 0.0167, 0.0002);
  EXPECT_NEAR(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180 / M_PI, 0.71,
              0.01);
}

}  // namespace
}  // namespace strata::data
