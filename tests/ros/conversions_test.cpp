#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <strata/ros/contract.hpp>
#include <strata/ros/conversions.hpp>

namespace strata::ros {
namespace {

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.5, -2.0, 0.25);
  return T;
}

TEST(RosConversions, PoseAndTransformRoundTrip) {
  const Eigen::Isometry3d T = some_pose();
  EXPECT_TRUE(from_pose_msg(to_pose_msg(T), "pose").isApprox(T, 1e-12));
  EXPECT_TRUE(from_transform_msg(to_transform_msg(T), "tf").isApprox(T, 1e-12));
}

TEST(RosConversions, UnnormalisedQuaternionIsNormalised) {
  geometry_msgs::Pose p = to_pose_msg(some_pose());
  p.orientation.w *= 3.0;
  p.orientation.x *= 3.0;
  p.orientation.y *= 3.0;
  p.orientation.z *= 3.0;
  EXPECT_TRUE(from_pose_msg(p, "pose").isApprox(some_pose(), 1e-12));
}

TEST(RosConversions, ZeroQuaternionAndNaNPositionAreErrorsNamingTheMessage) {
  geometry_msgs::Pose p;  // all zero: no rotation
  try {
    from_pose_msg(p, "odom pose");
    FAIL() << "a zero quaternion was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("odom pose"), std::string::npos) << e.what();
  }
  p.orientation.w = 1.0;
  p.position.x = NAN;
  EXPECT_THROW(from_pose_msg(p, "odom pose"), std::invalid_argument);
}

TEST(RosContract, ScanModeNames) {
  EXPECT_EQ(scan_mode_from_string(to_string(ScanMode::lines)), ScanMode::lines);
  EXPECT_EQ(scan_mode_from_string(to_string(ScanMode::cloud)), ScanMode::cloud);
  EXPECT_THROW(scan_mode_from_string("sweep"), std::invalid_argument);
}

}  // namespace
}  // namespace strata::ros
