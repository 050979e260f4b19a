#include <gtest/gtest.h>

#include <strata/data/parse_error.hpp>
#include <strata/robot/robot_model.hpp>
#include <string>

#include "robot/robot_fixtures.hpp"

namespace strata::robot {
namespace {

void expect_pose_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol = 1e-9) {
  EXPECT_TRUE(a.translation().isApprox(b.translation(), tol) ||
              (a.translation() - b.translation()).norm() < tol)
      << a.translation().transpose() << " vs " << b.translation().transpose();
  EXPECT_LT((a.linear() - b.linear()).norm(), tol) << "\n" << a.linear() << "\nvs\n" << b.linear();
}

Eigen::Isometry3d trans(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
Eigen::Isometry3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis));
}

TEST(RobotModel, PioneerJointsLaserAndGeometry) {
  const RobotModel m = load_robot_model(test::pioneer_urdf());
  EXPECT_EQ(m.name(), "pioneer2at");
  EXPECT_EQ(m.base_link(), "base_link");
  EXPECT_EQ(m.pan_joint().name, "pan_joint");
  EXPECT_EQ(m.tilt_joint().name, "tilt_joint");
  EXPECT_LE(m.tilt_joint().lower, -40.0 * M_PI / 180);
  EXPECT_GE(m.tilt_joint().upper, 40.0 * M_PI / 180);
  EXPECT_EQ(m.laser().link, "laser_link");
  EXPECT_EQ(m.laser().samples, 181);
  EXPECT_NEAR(m.laser().max_angle - m.laser().min_angle, M_PI, 1e-9);
  EXPECT_DOUBLE_EQ(m.laser().min_range, 0.1);
  EXPECT_DOUBLE_EQ(m.laser().max_range, 30.0);
  EXPECT_DOUBLE_EQ(m.laser().noise_stddev, 0.01);
  EXPECT_EQ(m.joints().size(), 7u);  // 4 wheels, pan, tilt, laser mount

  // Ground 0.11 m (wheel radius) below the axle-height base; 0.50 x 0.49 m overall.
  EXPECT_NEAR(m.ground_z(), -0.11, 1e-9);
  EXPECT_NEAR(m.body().max.x() - m.body().min.x(), 0.50, 1e-9);
  EXPECT_NEAR(m.body().max.y() - m.body().min.y(), 0.49, 1e-9);
  // Top of the laser housing: 0.15 + 0.12 + 0.1 - 0.02 + 0.185 / 2 above the base.
  EXPECT_NEAR(m.height(), 0.4425 + 0.11, 1e-9);
  ASSERT_EQ(m.ground_contacts().size(), 4u);
  for (const auto& c : m.ground_contacts()) {
    EXPECT_NEAR(std::abs(c.x()), 0.134, 1e-9);
    EXPECT_NEAR(std::abs(c.y()), 0.2, 1e-9);
    EXPECT_NEAR(c.z(), -0.11, 1e-9);
  }
}

TEST(RobotModel, PioneerForwardKinematicsByHand) {
  const RobotModel m = load_robot_model(test::pioneer_urdf());
  expect_pose_near(m.T_base_sensor(), trans(0.08, 0, 0.37));
  for (double pan : {0.0, M_PI / 2, -2.0}) {
    for (double tilt : {-0.7, 0.0, 0.3}) {
      // Written out: laser origin = (0.08, 0, 0.15) + Rz(pan) [(0, 0, 0.12) + Ry(tilt) (0, 0,
      // 0.1)].
      const Eigen::Vector3d o(0.08 + 0.1 * std::sin(tilt) * std::cos(pan),
                              0.1 * std::sin(tilt) * std::sin(pan), 0.27 + 0.1 * std::cos(tilt));
      Eigen::Isometry3d expected = trans(o.x(), o.y(), o.z());
      expected.linear() = (Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()))
                              .toRotationMatrix();
      expect_pose_near(m.T_base_laser(pan, tilt), expected);
    }
  }
}

TEST(RobotModel, SecondRobotOfDifferentShape) {
  const RobotModel m = parse_robot_model(test::mast_robot_urdf(), "mast_bot.urdf");
  EXPECT_EQ(m.base_link(), "base_footprint");
  EXPECT_EQ(m.pan_joint().name, "head_yaw");
  EXPECT_EQ(m.tilt_joint().name, "head_nod");
  EXPECT_TRUE(std::isinf(m.pan_joint().upper));
  EXPECT_EQ(m.laser().link, "scanner");
  EXPECT_EQ(m.laser().name, "hokuyo");
  EXPECT_EQ(m.laser().samples, 271);
  EXPECT_DOUBLE_EQ(m.laser().max_range, 20.0);
  EXPECT_DOUBLE_EQ(m.laser().noise_stddev, 0.02);
  EXPECT_DOUBLE_EQ(m.laser().update_rate, 40.0);
  // base_footprint is the ground; the top is the scanner sphere (0.15 + 0.2 + 1.0 + 0.05 + 0.04).
  EXPECT_DOUBLE_EQ(m.ground_z(), 0.0);
  EXPECT_NEAR(m.height(), 1.44, 1e-9);
  EXPECT_NEAR(m.body().max.x() - m.body().min.x(), 0.8, 1e-9);
  // One shape touches the ground only at z = 0.15: no contact shape, so the footprint corners.
  EXPECT_EQ(m.ground_contacts().size(), 4u);

  const double pan = 0.4, tilt = 0.25;
  const Eigen::Isometry3d expected = trans(-0.2, 0, 1.35) * rot(pan, Eigen::Vector3d::UnitZ()) *
                                     trans(0.1, 0, 0) * rot(tilt, -Eigen::Vector3d::UnitY()) *
                                     trans(0, 0, 0.05) * trans(0.05, 0, 0.02);
  expect_pose_near(m.T_base_laser(pan, tilt), expected);
}

void expect_parse_error(const std::string& xml, const std::string& needle) {
  try {
    parse_robot_model(xml, "bad.urdf");
    FAIL() << "no error; expected one mentioning '" << needle << "'";
  } catch (const data::ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.urdf"), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
  }
}

TEST(RobotModel, BadUrdfsFailClearly) {
  expect_parse_error(test::mast_robot_urdf("", false), "no laser");
  std::string wrong_link = test::mast_robot_urdf();
  wrong_link.replace(wrong_link.find("reference=\"scanner\""), 19, "reference=\"lidar\"");
  expect_parse_error(wrong_link, "'lidar' is not a link");
  std::string broken = test::mast_robot_urdf();
  broken.erase(broken.find("</robot>"));
  broken += "<link name=\"x\">\n";
  expect_parse_error(broken, "malformed XML");
  std::string one_joint = test::mast_robot_urdf();
  one_joint.replace(one_joint.find("type=\"continuous\""), 17, "type=\"fixed\"");
  expect_parse_error(one_joint, "1 movable joints");
  expect_parse_error(
      "<robot name=\"r\"><link name=\"a\"/>" +
          std::string("<gazebo reference=\"a\"><sensor type=\"ray\"><ray><scan><horizontal>"
                      "<samples>ten</samples></horizontal></scan></ray></sensor></gazebo></robot>"),
      "samples is not a number");
  // Issue 11: a sample count outside int's range was converted to int (undefined behaviour).
  for (const char* samples : {"1e308", "nan", "-5", "2e9"}) {
    expect_parse_error(
        "<robot name=\"r\"><link name=\"a\"/><gazebo reference=\"a\"><sensor "
        "type=\"ray\"><ray><scan><horizontal><samples>" +
            std::string(samples) + "</samples></horizontal></scan></ray></sensor></gazebo></robot>",
        "ray sensor samples must be in [1, 1000000]");
  }
  // Found by fuzz_urdf (a leak in urdfdom): joints that close a loop are named before urdfdom.
  expect_parse_error(
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>\n"
      "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n"
      "<gazebo reference=\"a\"><sensor type=\"ray\"><ray><scan><horizontal><samples>10"
      "</samples></horizontal></scan></ray></sensor></gazebo></robot>",
      "bad.urdf:3: joint 'ba' closes a loop: link 'a' would be its own ancestor");
  EXPECT_THROW(load_robot_model("/nonexistent/robot.urdf"), std::runtime_error);
}

// urdfdom skips a collision whose size does not parse, so the footprint silently lost the
// chassis; and it takes a joint 1e300 m long. Both are named with file and line.
TEST(RobotModel, SizesAndOriginsMustBeFiniteAndOfARobot) {
  const auto with = [](const std::string& from, const std::string& to) {
    std::string u = test::mast_robot_urdf();
    u.replace(u.find(from), from.size(), to);
    return u;
  };
  expect_parse_error(with("<box size=\"0.8 0.6 0.2\"/>", "<box size=\"nan 0.6 0.2\"/>"),
                     "<box> size 'nan 0.6 0.2' is not finite numbers");
  expect_parse_error(with("<box size=\"0.8 0.6 0.2\"/>", "<box size=\"-0.8 0.6 0.2\"/>"),
                     "link 'chassis': <box> size must be in (0, 1000] m");
  expect_parse_error(with("radius=\"0.03\"", "radius=\"0\""),
                     "link 'mast': <cylinder> radius must be in (0, 1000] m");
  expect_parse_error(with("<origin xyz=\"0 0 1.0\"/>", "<origin xyz=\"0 0 1e300\"/>"),
                     "the origin of joint 'head_yaw' lies more than 1 km from its parent");
  expect_parse_error(with("<origin xyz=\"0.1 0 0\"/>", "<origin xyz=\"0.1 0 0\" rpy=\"0 inf 0\"/>"),
                     "<origin> rpy '0 inf 0' is not finite numbers");
  EXPECT_NO_THROW(parse_robot_model(test::mast_robot_urdf(), "good.urdf"));
}

}  // namespace
}  // namespace strata::robot
