#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/threedtk_reader.hpp>

#include "test_support.hpp"

namespace strata::data {
namespace {

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(ThreeDtk, AxesBecomeForwardLeftUpInMetres) {
  EXPECT_TRUE(from_3dtk_point({0, 0, 100}).isApprox(Eigen::Vector3d(1, 0, 0)));   // forward
  EXPECT_TRUE(from_3dtk_point({100, 0, 0}).isApprox(Eigen::Vector3d(0, -1, 0)));  // right
  EXPECT_TRUE(from_3dtk_point({0, 100, 0}).isApprox(Eigen::Vector3d(0, 0, 1)));   // up
}

TEST(ThreeDtk, TransformConversionCommutesWithPointConversion) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-500, 500);
  for (int k = 0; k < 20; ++k) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    T.topRightCorner<3, 1>() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Isometry3d ours = from_3dtk_transform(T);
    EXPECT_NEAR(ours.linear().determinant(), 1.0, 1e-12);
    const Eigen::Vector3d world_3dtk = T.topLeftCorner<3, 3>() * p + T.topRightCorner<3, 1>();
    EXPECT_TRUE((ours * from_3dtk_point(p)).isApprox(from_3dtk_point(world_3dtk), 1e-12));
  }
}

TEST(ThreeDtk, PoseFileUsesRxRyRzInDegrees) {
  const auto dir = test::temp_dir("3dtk");
  const std::string path = (dir / "scan000.pose").string();
  write_file_atomically(path, "0 0 100\n0 90 0\n");
  // 90 degrees about 3DTK's up axis; 3DTK forward (z) goes to 3DTK x (right), i.e. ours -y.
  const Eigen::Isometry3d T = read_3dtk_pose(path);
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
}

TEST(ThreeDtk, MalformedFilesNameFileAndLine) {
  const auto dir = test::temp_dir("3dtk");
  const std::string p3d = (dir / "scan000.3d").string();
  write_file_atomically(p3d, "1 2 3\n4 5\n");
  try {
    read_3dtk_points(p3d);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("scan000.3d:2:"), std::string::npos) << e.what();
  }
  write_file_atomically(p3d, "1 2 3\n4 5 x6\n");
  EXPECT_THROW(read_3dtk_points(p3d), ParseError);
  const std::string pose = (dir / "scan000.pose").string();
  write_file_atomically(pose, "0 0 0\n");
  EXPECT_THROW(read_3dtk_pose(pose), ParseError);
  const std::string frames = (dir / "scan000.frames").string();
  write_file_atomically(frames, "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_THROW(read_3dtk_last_frame(frames), ParseError);
  // Issue 11: a matrix that is no rotation (1e308 on the diagonal) would be an Isometry3d that is
  // not one.
  write_file_atomically(frames, "1e308 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 1\n");
  try {
    read_3dtk_last_frame(frames);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("scan000.frames:1: the 3 x 3 part"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_3dtk_scan(dir.string(), 7), std::runtime_error);  // missing files
}

class ThreeDtkRealData : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::shared_data("3dtk_dat_three_scans");
    if (!dir_) GTEST_SKIP() << test::missing_data_message("3dtk_dat_three_scans");
  }
  std::optional<std::string> dir_;
};

TEST_F(ThreeDtkRealData, ListsAndReadsTheThreeScans) {
  EXPECT_EQ(list_3dtk_scans(*dir_), (std::vector<int>{0, 1, 2}));
  const Scan s = read_3dtk_scan(*dir_, 1);
  EXPECT_EQ(s.points.size(), 81360u);
  // SOURCE.md: about 1.57 m forward from scan 0 to scan 1.
  EXPECT_NEAR(s.T_world_sensor.translation().x(), 1.56917, 1e-5);
  EXPECT_NEAR(s.T_world_sensor.translation().y(), 0.03106, 1e-5);
  EXPECT_NEAR(s.T_world_sensor.translation().z(), -0.07508, 1e-5);
}

TEST_F(ThreeDtkRealData, FirstFrameEqualsPoseFile) {
  // SOURCE.md: the first line of scan002.frames is the Euler pose of scan002.pose.
  std::ifstream in(*dir_ + "/slam6d_2009_frames/scan002.frames");
  std::string first;
  std::getline(in, first);
  const auto tmp = test::temp_dir("3dtk");
  write_file_atomically((tmp / "first.frames").string(), first + "\n");
  const Eigen::Isometry3d from_frames = read_3dtk_last_frame((tmp / "first.frames").string());
  const Eigen::Isometry3d from_pose = read_3dtk_pose(*dir_ + "/scan002.pose");
  EXPECT_LT((from_frames.translation() - from_pose.translation()).norm(), 1e-6);
  EXPECT_LT(angle_between(from_frames.linear(), from_pose.linear()), 1e-5);
}

TEST_F(ThreeDtkRealData, PoseAndSlam6dResultAgreeAsDocumented) {
  // SOURCE.md table: the two pose sources differ by <= 1.7 cm and <= 0.8 degrees.
  for (int i : {1, 2}) {
    const Scan a = read_3dtk_scan(*dir_, i, ThreeDtkPoseSource::initial_pose);
    const Scan b =
        read_3dtk_scan(*dir_, i, ThreeDtkPoseSource::last_frame, *dir_ + "/slam6d_2009_frames");
    EXPECT_LT((a.T_world_sensor.translation() - b.T_world_sensor.translation()).norm(), 0.017);
    EXPECT_LT(angle_between(a.T_world_sensor.linear(), b.T_world_sensor.linear()),
              0.8 * M_PI / 180);
  }
}

}  // namespace
}  // namespace strata::data
