// open_kitti_folder: Velodyne poses from camera poses and Tr, the three folder layouts, frame
// numbers from file names, and bad input named by file and line.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <strata/data/atomic_file.hpp>
#include <strata/data/kitti_poses.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/scan_source.hpp>

#include "data/source_test_support.hpp"
#include "test_support.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;
using test_sources::contains;
using test_sources::error_of;
using test_sources::expect_pose_near;
using test_sources::pose;

std::string rows(const Eigen::Isometry3d& T) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) out << (r + c ? " " : "") << T.matrix()(r, c);
  }
  return out.str() + "\n";
}

void write_bin(const fs::path& path, const std::vector<Eigen::Vector3f>& points) {
  std::string bytes(points.size() * 12, '\0');
  for (std::size_t i = 0; i < points.size(); ++i) std::memcpy(&bytes[i * 12], points[i].data(), 12);
  write_file_atomically(path.string(), bytes);
}

// The mount KITTI's calib describes: camera x right = -y_velo, y down = -z_velo, z = x_velo.
Eigen::Isometry3d T_cam_velo() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  T.translation() << -0.01, -0.05, -0.3;
  return T;
}

// The truth: the Velodyne moves 1 m forward and turns 0.1 rad left between frames 0 and 1.
const Eigen::Isometry3d kVelo1 = pose(1.0, 0.02, 0.0, 0.1);

enum class Layout { kitti_names, shared_names, sequences };

// Writes frames 0 and 1 with their camera poses P_i = Tr * T_velo0_velo_i * Tr^-1.
fs::path write_kitti(const fs::path& root, Layout layout) {
  const fs::path dir = layout == Layout::sequences ? root / "sequences" / "00" : root;
  const fs::path scans = layout == Layout::shared_names ? dir : dir / "velodyne";
  fs::create_directories(scans);
  write_bin(scans / "000000.bin", {{1, 2, 3}, {4, 5, 6}});
  write_bin(scans / "000001.bin", {{7, 8, 9}});
  const std::string poses =
      rows(Eigen::Isometry3d::Identity()) + rows(T_cam_velo() * kVelo1 * T_cam_velo().inverse());
  const std::string calib = "P0: 7 0 6 0 0 7 1 0 0 0 1 0\nTr: " + rows(T_cam_velo());
  switch (layout) {
    case Layout::kitti_names:
      write_file_atomically((dir / "poses.txt").string(), poses);
      write_file_atomically((dir / "calib.txt").string(), calib);
      write_file_atomically((dir / "times.txt").string(), "0.000000e+00\n1.036e-01\n");
      break;
    case Layout::shared_names:
      write_file_atomically((dir / "poses_00_first2.txt").string(), poses);
      write_file_atomically((dir / "calib_00.txt").string(), calib);
      break;
    case Layout::sequences:
      fs::create_directories(root / "poses");
      write_file_atomically((root / "poses" / "00.txt").string(), poses);
      write_file_atomically((dir / "calib.txt").string(), calib);
      break;
  }
  return dir;
}

class KittiLayouts : public ::testing::TestWithParam<Layout> {};

TEST_P(KittiLayouts, VelodynePosesFollowFromCameraPosesAndTr) {
  const fs::path dir = write_kitti(test::temp_dir("kitti_source"), GetParam());
  const auto source = open_kitti_folder(dir.string());
  ASSERT_EQ(source->size(), 2u);
  EXPECT_EQ(source->info().format, SourceFormat::kitti);
  EXPECT_TRUE(source->info().has_ground_truth);
  const SourceScan s0 = source->read(0), s1 = source->read(1);
  EXPECT_EQ(s0.name, "000000.bin");
  EXPECT_EQ(s0.scan.points, (std::vector<Eigen::Vector3f>{{1, 2, 3}, {4, 5, 6}}));
  expect_pose_near(s0.T_odom_base, Eigen::Isometry3d::Identity(), 1e-12, 1e-12);
  expect_pose_near(s1.T_odom_base, kVelo1, 1e-12, 1e-12);
  expect_pose_near(s1.scan.T_world_sensor, kVelo1, 1e-12, 1e-12);
  ASSERT_TRUE(s1.T_world_base_true);
  EXPECT_EQ(s1.T_world_base_true->matrix(), s1.T_odom_base.matrix());
  EXPECT_EQ(s1.scan.stamp, GetParam() == Layout::kitti_names ? 0.1036 : 0.1);
}

INSTANTIATE_TEST_SUITE_P(Names, KittiLayouts,
                         ::testing::Values(Layout::kitti_names, Layout::shared_names,
                                           Layout::sequences));

TEST(KittiSource, NumberedScansTakeTheirLineOfThePosesFile) {
  const fs::path dir = write_kitti(test::temp_dir("kitti_source"), Layout::kitti_names);
  fs::remove(dir / "velodyne" / "000000.bin");  // a subset of the sequence: frame 1 only
  const auto source = open_kitti_folder(dir.string());
  ASSERT_EQ(source->size(), 1u);
  expect_pose_near(source->read(0).T_odom_base, kVelo1, 1e-12, 1e-12);
  write_bin(dir / "velodyne" / "000005.bin", {{1, 1, 1}});  // frame 5, but only 2 poses
  EXPECT_TRUE(contains(error_of([&] { open_kitti_folder(dir.string()); }),
                       "poses.txt:2: ends after 2 poses, but 6 are needed (scan 000005.bin"));
}

TEST(KittiSource, NumberedScansGoInNumberOrderAndOthersInNameOrder) {
  const fs::path dir = write_kitti(test::temp_dir("kitti_source"), Layout::kitti_names);
  fs::remove_all(dir / "velodyne");
  fs::remove(dir / "times.txt");
  fs::create_directories(dir / "velodyne");
  std::string poses;  // frame k: the Velodyne k metres forward
  for (int k = 0; k <= 10; ++k) {
    poses += rows(T_cam_velo() * pose(k, 0, 0) * T_cam_velo().inverse());
  }
  write_file_atomically((dir / "poses.txt").string(), poses);
  write_bin(dir / "velodyne" / "10.bin", {{1, 1, 1}});
  write_bin(dir / "velodyne" / "9.bin", {{1, 1, 1}});
  auto source = open_kitti_folder(dir.string());
  ASSERT_EQ(source->size(), 2u);
  EXPECT_EQ(source->name(0), "9.bin");  // by name, "10.bin" would come first
  EXPECT_NEAR(source->read(0).T_odom_base.translation().x(), 9.0, 1e-9);
  EXPECT_NEAR(source->read(1).T_odom_base.translation().x(), 10.0, 1e-9);
  EXPECT_NEAR(source->read(1).scan.stamp, 1.0, 1e-12);    // no times.txt: 0.1 s per frame
  write_bin(dir / "velodyne" / "last.bin", {{1, 1, 1}});  // not a number: all go in name order
  source = open_kitti_folder(dir.string());
  ASSERT_EQ(source->size(), 3u);
  EXPECT_EQ(source->name(0), "10.bin");
  EXPECT_NEAR(source->read(0).T_odom_base.translation().x(), 0.0, 1e-9);
  EXPECT_NEAR(source->read(2).T_odom_base.translation().x(), 2.0, 1e-9);
}

TEST(KittiSource, MalformedFilesNameFileAndLine) {
  const fs::path dir = write_kitti(test::temp_dir("kitti_source"), Layout::kitti_names);
  write_file_atomically((dir / "poses.txt").string(),
                        rows(Eigen::Isometry3d::Identity()) + "1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_TRUE(contains(error_of([&] { open_kitti_folder(dir.string()); }),
                       "poses.txt:2: expected 12 numbers"));
  write_file_atomically((dir / "poses.txt").string(),
                        rows(Eigen::Isometry3d::Identity()) + "2 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(contains(error_of([&] { open_kitti_folder(dir.string()); }),
                       "poses.txt:2: the 3 x 3 part is not a rotation"));
  write_file_atomically((dir / "poses.txt").string(),
                        rows(Eigen::Isometry3d::Identity()) + rows(Eigen::Isometry3d::Identity()));
  write_file_atomically((dir / "calib.txt").string(), "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(
      contains(error_of([&] { open_kitti_folder(dir.string()); }), "calib.txt: no 'Tr:' line"));
  write_file_atomically((dir / "calib.txt").string(), "P0: 1\nTr: 1 0 0 0 0 1 0 0 0 0 1 x\n");
  EXPECT_TRUE(contains(error_of([&] { open_kitti_folder(dir.string()); }), "calib.txt:2:"));
}

TEST(KittiSource, MissingAmbiguousAndEmptyFoldersAreNamed) {
  const fs::path dir = write_kitti(test::temp_dir("kitti_source"), Layout::kitti_names);
  write_file_atomically((dir / "07.txt").string(), rows(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(contains(error_of([&] { open_kitti_folder(dir.string()); }),
                       dir.string() + ": several poses files (07.txt, poses.txt)"));
  KittiSourceOptions o;  // naming the file resolves it
  o.poses = (dir / "poses.txt").string();
  EXPECT_EQ(open_kitti_folder(dir.string(), o)->size(), 2u);
  fs::remove(dir / "07.txt");
  fs::remove(dir / "calib.txt");
  EXPECT_TRUE(contains(error_of([&] { open_kitti_folder(dir.string()); }),
                       dir.string() + ": no calib file"));
  fs::remove_all(dir / "velodyne");
  EXPECT_TRUE(contains(error_of([&] { open_kitti_folder(dir.string()); }),
                       dir.string() + ": no .bin scans"));
}

TEST(KittiSource, CorruptScanIsAReadErrorNamingTheFile) {
  const fs::path dir = write_kitti(test::temp_dir("kitti_source"), Layout::kitti_names);
  write_file_atomically((dir / "velodyne" / "000001.bin").string(), std::string(13, '\0'));
  const auto source = open_kitti_folder(dir.string());
  EXPECT_EQ(source->read(0).scan.points.size(), 2u);
  EXPECT_TRUE(contains(error_of([&] { source->read(1); }), "000001.bin: at byte"));
  EXPECT_THROW(source->read(1), ParseError);
}

TEST(KittiSourceRealData, RelativePoseOfFramesZeroAndOneIsTheStatedOne) {
  const auto dir = test::shared_data("kitti00_frames_000000_000001");
  if (!dir) GTEST_SKIP() << test::missing_data_message("kitti00_frames_000000_000001");
  const auto source = open_kitti_folder(*dir);
  ASSERT_EQ(source->size(), 2u);
  const SourceScan s0 = source->read(0), s1 = source->read(1);
  EXPECT_EQ(s0.scan.points.size(), 124668u);
  EXPECT_EQ(s1.scan.points.size(), 124605u);
  // SOURCE.md: T_v0<-v1 = Tr^-1 * P0^-1 * P1 * Tr, printed to 7 decimals.
  Eigen::Matrix4d stated;
  stated << 0.9999968, -0.0020607, -0.0011729, 0.8587676,  //
      0.0020613, 0.9999980, 0.0005118, 0.0465165,          //
      0.0011718, -0.0005143, 0.9999991, 0.0222404,         //
      0, 0, 0, 1;
  const Eigen::Matrix4d got = (s0.T_odom_base.inverse() * s1.T_odom_base).matrix();
  EXPECT_LT((got - stated).cwiseAbs().maxCoeff(), 2e-6) << got;
  expect_pose_near(s0.T_odom_base, Eigen::Isometry3d::Identity(), 1e-6, 1e-6);  // P0 = I
}

}  // namespace
}  // namespace strata::data
