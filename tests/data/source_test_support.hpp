#pragma once
// Helpers of the scan-source tests: poses, pose comparison and the message of an exception.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <exception>
#include <functional>
#include <string>

namespace strata::data::test_sources {

/// Translation (x, y, z) [m] then a rotation of `angle` [rad] about `axis`.
inline Eigen::Isometry3d pose(double x, double y, double z, double angle = 0.0,
                              const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return T;
}

inline void expect_pose_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                             double trans_tol, double rot_tol) {
  EXPECT_LT((a.translation() - b.translation()).norm(), trans_tol)
      << a.translation().transpose() << " vs " << b.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle(), rot_tol);
}

/// what() of the exception `f` throws, or "(no exception)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

/// True when `text` contains `part`; for EXPECT_TRUE with the text shown on failure.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

}  // namespace strata::data::test_sources
