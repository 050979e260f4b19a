#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <strata/ros/scan_messages.hpp>

namespace strata::ros {
namespace {

TEST(ScanMessages, LineReturnsLieAtTheirBeamAnglesAndInvalidOnesAreDropped) {
  sensor_msgs::LaserScan line;
  line.angle_min = -M_PI / 2;
  line.angle_increment = M_PI / 2;
  line.range_min = 0.1f;
  line.range_max = 30.0f;
  const float inf = std::numeric_limits<float>::infinity();
  line.ranges = {2.0f, 3.0f, inf, 0.05f, NAN};  // right, ahead, left: no return, junk, invalid
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  T.translation() = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
  std::vector<Eigen::Vector3f> points;
  append_line_points(line, T, 0.1, 30.0, points);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].isApprox(Eigen::Vector3f(0.0f, -2.0f, 1.0f), 1e-6f));
  EXPECT_TRUE(points[1].isApprox(Eigen::Vector3f(3.0f, 0.0f, 1.0f), 1e-6f));
  // The robot's own laser limits apply too.
  points.clear();
  append_line_points(line, T, 0.1, 2.5, points);
  EXPECT_EQ(points.size(), 1u);
}

TEST(ScanMessages, CloudWithExtraFieldsAndPaddingGivesItsFinitePoints) {
  sensor_msgs::PointCloud2 c =
      make_cloud({{"intensity"}, {"x"}, {"y"}, {"z"}}, {7.0f, 1.0f, 2.0f, 3.0f,     //
                                                        7.0f, NAN, 0.0f, 0.0f,      //
                                                        7.0f, 0.0f, 0.0f, 40.0f});  // too far
  const Eigen::Isometry3f T(Eigen::Translation3f(10.0f, 0.0f, 0.0f));
  const std::vector<Eigen::Vector3f> pts = cloud_points(c, T, 0.1, 30.0);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_TRUE(pts[0].isApprox(Eigen::Vector3f(11.0f, 2.0f, 3.0f)));
}

TEST(ScanMessages, ACloudsRangeIsMeasuredFromTheSensorNotTheCloudsFrame) {
  // A cloud in the base frame, the sensor 1 m above the base: a point 5 cm above the base is
  // 0.95 m from the sensor (kept), one 5 cm under the sensor is too close (dropped).
  const sensor_msgs::PointCloud2 c =
      make_cloud({{"x"}, {"y"}, {"z"}}, {0.0f, 0.0f, 0.05f, 0.0f, 0.0f, 0.95f});
  const Eigen::Isometry3f T_sensor_base(Eigen::Translation3f(0.0f, 0.0f, -1.0f));
  const std::vector<Eigen::Vector3f> pts = cloud_points(c, T_sensor_base, 0.1, 30.0);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].z(), -0.95f, 1e-6f);
}

TEST(ScanMessages, ALineWithNonFiniteAnglesGivesNoPoints) {
  sensor_msgs::LaserScan line;
  line.angle_min = NAN;
  line.angle_increment = 0.1f;
  line.range_min = 0.1f;
  line.range_max = 30.0f;
  line.ranges = {1.0f, 2.0f};
  std::vector<Eigen::Vector3f> points;
  append_line_points(line, Eigen::Isometry3f::Identity(), 0.1, 30.0, points);
  EXPECT_TRUE(points.empty());
}

TEST(ScanMessages, MakeCloudNeedsWholePoints) {
  EXPECT_THROW(make_cloud({{"x"}, {"y"}, {"z"}}, {1.0f, 2.0f}), std::invalid_argument);
  // A cloud it makes decodes (cloud_points_test.cpp tests the decoder's errors).
  const sensor_msgs::PointCloud2 c = make_cloud({{"x"}, {"y"}, {"z"}}, {1.0f, 2.0f, 3.0f});
  EXPECT_EQ(cloud_points(c, Eigen::Isometry3f::Identity(), 0.0, 10.0).size(), 1u);
}

}  // namespace
}  // namespace strata::ros
