// Localization between 3D scans (MappingPipeline::localize): one laser line, weighed by MCL
// against the map of a first 3D scan, puts the robot back where the simulator has it although
// its odometry is 0.16 m and 2 degrees off; the map and the pose graph stay as they were. And
// tilt_from_odometry: a scan goes in with the roll and pitch odometry measured against gravity.

#include <gtest/gtest.h>

#include <cmath>
#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/world.hpp>

namespace strata::estimation {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Foyer {
  sim::RayCaster world{sim::load_world(std::string(STRATA_SOURCE_DIR) + "/data/worlds/indoor.sdf")};
  robot::RobotModel model =
      robot::load_robot_model(std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf");

  // The base standing on the floor (z = 0) of the world at (x, y, yaw).
  Eigen::Isometry3d on_floor(double x, double y, double yaw) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() << x, y, -model.ground_z();
    return T;
  }
  // A scan of `pattern` taken at the true pose, reported with the odometry pose `T_odom_base`.
  ScanInput scan(const data::TiltScanPattern& pattern, const Eigen::Isometry3d& T_true,
                 const Eigen::Isometry3d& T_odom_base, std::uint64_t seed) const {
    sim::LidarParams lp;
    lp.seed = seed;
    const auto lines = robot::scan_lines(robot::scan_pattern_for(model.laser(), pattern), model);
    ScanInput in;
    in.points_sensor = sim::simulate_scan(world, model, lines, T_true, lp).points;
    in.T_odom_base = T_odom_base;
    in.T_base_sensor = model.T_base_sensor();
    return in;
  }
  MappingPipelineParams params() const {
    MappingPipelineParams p;
    p.base_height = -model.ground_z();
    p.insert.min_range = model.laser().min_range;
    p.insert.max_range = model.laser().max_range;
    return p;
  }
};

data::TiltScanPattern full_scan() {
  data::TiltScanPattern p;
  p.tilt_step = 2.0 * kDeg;  // half the paper's lines: quicker, still a full 3D scan
  return p;
}

data::TiltScanPattern laser_line() {
  data::TiltScanPattern p;
  p.pan_count = 1;
  p.tilt_min = p.tilt_max = 0.0;
  return p;
}

double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

TEST(PipelineLocalize, ALaserLineCorrectsTheOdometryBetweenScans) {
  const Foyer f;
  // The map frame is the world's: the first scan's odometry is its true pose.
  const Eigen::Isometry3d T0 = f.on_floor(0.0, 0.0, M_PI);
  MappingPipeline pipeline(f.params());
  pipeline.add_scan(f.scan(full_scan(), T0, T0, 1));
  const std::uint64_t revision = pipeline.map().revision();

  const Eigen::Isometry3d T_true = f.on_floor(-1.5, 1.0, 2.0);
  const Eigen::Isometry3d T_odom = f.on_floor(-1.38, 0.9, 2.0 + 2.0 * kDeg);  // 0.156 m, 2 deg off
  const LocalizeReport r = pipeline.localize(f.scan(laser_line(), T_true, T_odom, 2));
  ASSERT_TRUE(r.applied) << r.reason;
  EXPECT_GT(r.beams, 30u);  // of 181, after the voxel filter and in mapped cells
  const Eigen::Isometry3d T_est = pipeline.T_map_odom() * T_odom;
  EXPECT_LT((T_est.translation() - T_true.translation()).head<2>().norm(), 0.04);
  EXPECT_LT(std::abs(yaw_of(T_est) - yaw_of(T_true)), 1.0 * kDeg);
  EXPECT_TRUE(T_est.isApprox(r.T_map_base, 1e-9));
  // Nothing was inserted and no node added.
  EXPECT_EQ(pipeline.map().revision(), revision);
  EXPECT_EQ(pipeline.graph().nodes.size(), 1u);
  EXPECT_EQ(pipeline.counts().localizations_applied, 1u);

  // The next 3D scan starts from there and goes in at the true pose.
  const ScanReport s = pipeline.add_scan(f.scan(full_scan(), T_true, T_odom, 3));
  EXPECT_EQ(s.verdict, ScanVerdict::registered) << s.reason;
  EXPECT_LT((s.T_map_base.translation() - T_true.translation()).head<2>().norm(), 0.03);
}

TEST(PipelineLocalize, SaysWhyItCannotLocalize) {
  const Foyer f;
  const Eigen::Isometry3d T0 = f.on_floor(0.0, 0.0, M_PI);
  MappingPipeline empty(f.params());
  const LocalizeReport before = empty.localize(f.scan(laser_line(), T0, T0, 1));
  EXPECT_FALSE(before.applied);
  EXPECT_EQ(before.reason, "no scan was inserted yet");

  MappingPipelineParams p = f.params();
  p.use_mcl = false;
  MappingPipeline without_mcl(p);
  without_mcl.add_scan(f.scan(full_scan(), T0, T0, 1));
  const Eigen::Isometry3d T_odom = f.on_floor(-1.0, 0.5, 2.0);
  const LocalizeReport off = without_mcl.localize(f.scan(laser_line(), T_odom, T_odom, 2));
  EXPECT_FALSE(off.applied);
  EXPECT_EQ(off.reason, "MCL is off (use_mcl)");
  // Odometry alone then, as before.
  EXPECT_TRUE((without_mcl.T_map_odom() * T_odom).isApprox(T_odom, 1e-9));

  ScanInput bad = f.scan(laser_line(), T0, T0, 3);
  bad.T_odom_base.translation().x() = NAN;
  EXPECT_THROW(empty.localize(bad), std::invalid_argument);
}

// A line whose beams mostly end where the map holds nothing is not enough to localize by: with
// fewer than acceptance.min_localization_beams in mapped cells the particles' weights hardly
// differ, and the estimate would move by chance. The same line as above, which gives some 50
// such beams, localizes with the default of 30 and does not when 1000 are asked for; the
// odometry's prediction then stands.
TEST(PipelineLocalize, TooFewBeamsInMappedCellsLeaveTheOdometry) {
  const Foyer f;
  const Eigen::Isometry3d T0 = f.on_floor(0.0, 0.0, M_PI);
  const Eigen::Isometry3d T_true = f.on_floor(-1.5, 1.0, 2.0);
  const Eigen::Isometry3d T_odom = f.on_floor(-1.38, 0.9, 2.0 + 2.0 * kDeg);
  for (const int min_beams : {30, 1000}) {
    SCOPED_TRACE(min_beams);
    MappingPipelineParams p = f.params();
    p.acceptance.min_localization_beams = min_beams;
    MappingPipeline pipeline(p);
    pipeline.add_scan(f.scan(full_scan(), T0, T0, 1));
    const LocalizeReport r = pipeline.localize(f.scan(laser_line(), T_true, T_odom, 2));
    const Eigen::Isometry3d T_est = pipeline.T_map_odom() * T_odom;
    if (min_beams == 30) {
      ASSERT_TRUE(r.applied) << r.reason;
      EXPECT_LT((T_est.translation() - T_true.translation()).head<2>().norm(), 0.04);
    } else {
      EXPECT_FALSE(r.applied);
      EXPECT_NE(r.reason.find("min_localization_beams"), std::string::npos) << r.reason;
      EXPECT_GT(r.beams, 0u);
      EXPECT_TRUE(T_est.isApprox(T_odom, 1e-9));  // the map frame is the odometry's still
      EXPECT_EQ(pipeline.counts().localizations_applied, 0u);
    }
  }
  MappingPipelineParams bad = f.params();
  bad.acceptance.min_localization_beams = -1;
  EXPECT_NE(validate(bad).find("min_localization_beams"), std::string::npos);
}

// After a localization the prediction is close: a registration that would move the next scan
// farther from it than acceptance.max_translation_after_localization (0.1 m, plus 0.1 m per
// metre driven since) is not taken. Here the robot slid 0.25 m after the localization without
// the odometry noticing; without the localization, or with the gate at 0, the same
// registration is taken.
TEST(PipelineLocalize, ARegistrationFarFromAFreshLocalizationIsNotTaken) {
  const Foyer f;
  const Eigen::Isometry3d T0 = f.on_floor(0.0, 0.0, M_PI);
  const Eigen::Isometry3d T1 = f.on_floor(-1.0, 0.5, M_PI);
  const Eigen::Isometry3d T2 = f.on_floor(-1.25, 0.5, M_PI);
  for (const int variant : {0, 1, 2}) {  // 0: localized; 1: localized, gate off; 2: not localized
    SCOPED_TRACE(variant);
    MappingPipelineParams p = f.params();
    if (variant == 1) p.acceptance.max_translation_after_localization = 0.0;
    MappingPipeline pipeline(p);
    pipeline.add_scan(f.scan(full_scan(), T0, T0, 1));
    if (variant != 2) {
      const LocalizeReport l = pipeline.localize(f.scan(laser_line(), T1, T1, 2));
      ASSERT_TRUE(l.applied) << l.reason;
    }
    const ScanReport r = pipeline.add_scan(f.scan(full_scan(), T2, T1, 3));
    if (variant == 0) {
      EXPECT_EQ(r.verdict, ScanVerdict::rejected);
      EXPECT_NE(r.reason.find("than the localization"), std::string::npos) << r.reason;
    } else {
      ASSERT_EQ(r.verdict, ScanVerdict::registered) << r.reason;
      EXPECT_LT((r.T_map_base.translation() - T2.translation()).head<2>().norm(), 0.03);
    }
  }
  MappingPipelineParams bad = f.params();
  bad.acceptance.max_translation_after_localization = -0.1;
  EXPECT_NE(validate(bad).find("max_translation_after_localization"), std::string::npos);
}

// With the odometry's tilt measured against gravity, a scan goes in with exactly that roll and
// pitch while registration still finds its position and heading; without it, registration's
// own tilt (off by some hundredths of a degree from the noise) is what goes in.
TEST(PipelineTilt, ScansGoInWithTheTiltOdometryMeasured) {
  const Foyer f;
  const Eigen::Isometry3d T0 = f.on_floor(0.0, 0.0, M_PI);
  const Eigen::Isometry3d T_true = f.on_floor(-1.5, 1.0, 2.0);
  const Eigen::Isometry3d T_odom = f.on_floor(-1.45, 0.97, 2.0 + 1.0 * kDeg);
  const auto tilt = [](const Eigen::Isometry3d& T) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(-yaw_of(T), Eigen::Vector3d::UnitZ()) * T.linear());
  };
  for (const bool from_odometry : {true, false}) {
    MappingPipelineParams p = f.params();
    p.tilt_from_odometry = from_odometry;
    MappingPipeline pipeline(p);
    pipeline.add_scan(f.scan(full_scan(), T0, T0, 1));
    const ScanReport r = pipeline.add_scan(f.scan(full_scan(), T_true, T_odom, 2));
    ASSERT_EQ(r.verdict, ScanVerdict::registered) << r.reason;
    EXPECT_LT((r.T_map_base.translation() - T_true.translation()).head<2>().norm(), 0.03);
    EXPECT_LT(std::abs(yaw_of(r.T_map_base) - yaw_of(T_true)), 0.5 * kDeg);
    const double tilt_error =
        Eigen::AngleAxisd(tilt(r.T_map_base).transpose() * tilt(T_odom)).angle();
    if (from_odometry)
      EXPECT_LT(tilt_error, 1e-9);
    else
      EXPECT_GT(tilt_error, 1e-6)
          << "registration found the level tilt exactly; the test shows nothing";
  }
}

// A base pitched by 5 degrees whose odometry says level (planar odometry): registration finds
// the pitch, the scan still goes in level as tilt_from_odometry says, and the first such scan
// carries a warning naming the switch (the next ones register against the map that scan
// tilted, and find less). With the pitch measured nothing is reported. (The acceptance takes a
// correction of up to 5 degrees plus 2 per metre driven: 5.6 for the first scan, 0.3 m on.)
TEST(PipelineTilt, PlanarOdometryOnATiltedBaseIsReported) {
  const Foyer f;
  const auto pitched = [](Eigen::Isometry3d T, double pitch) {
    T.linear() = T.linear() * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return T;
  };
  for (const bool measured : {false, true}) {
    MappingPipelineParams p = f.params();
    p.tilt_from_odometry = true;
    MappingPipeline pipeline(p);
    const Eigen::Isometry3d T0 = f.on_floor(0.0, 0.0, M_PI);
    pipeline.add_scan(f.scan(full_scan(), T0, T0, 1));
    std::vector<std::string> warnings;
    for (int k = 1; k <= 4; ++k) {
      const Eigen::Isometry3d level = f.on_floor(-0.3 * k, 0.1 * k, M_PI - 0.05 * k);
      const Eigen::Isometry3d T_true = pitched(level, 5.0 * kDeg);
      const ScanReport r = pipeline.add_scan(f.scan(full_scan(), T_true, measured ? T_true : level,
                                                    static_cast<std::uint64_t>(k + 1)));
      ASSERT_EQ(r.verdict, ScanVerdict::registered) << r.reason;
      if (measured) {
        EXPECT_LT(r.tilt_disagreement,
                  1.5 * kDeg);  // registration's own error; the warning needs 3
      } else if (k == 1) {
        EXPECT_NEAR(r.tilt_disagreement, 5.0 * kDeg, 1.5 * kDeg);
        EXPECT_FALSE(r.warning.empty());
      }
      if (!r.warning.empty()) warnings.push_back(r.warning);
    }
    const PipelineCounts c = pipeline.counts();
    EXPECT_EQ(c.tilt_checks, 4u);
    if (measured) {
      EXPECT_TRUE(warnings.empty());
      EXPECT_EQ(c.tilt_disagreements, 0u);
    } else {
      ASSERT_EQ(warnings.size(), 1u) << "one warning, on the first scan";
      EXPECT_NE(warnings[0].find("pipeline.tilt_from_odometry: false"), std::string::npos)
          << warnings[0];
      EXPECT_GE(c.tilt_disagreements, 1u);
    }
  }
  // Without tilt_from_odometry nothing is compared.
  MappingPipeline off(f.params());
  const Eigen::Isometry3d T0 = f.on_floor(0.0, 0.0, M_PI);
  off.add_scan(f.scan(full_scan(), T0, T0, 1));
  const Eigen::Isometry3d T1 = f.on_floor(-0.3, 0.1, M_PI);
  EXPECT_TRUE(std::isnan(off.add_scan(f.scan(full_scan(), T1, T1, 2)).tilt_disagreement));
  EXPECT_EQ(off.counts().tilt_checks, 0u);
}

}  // namespace
}  // namespace strata::estimation
