// Monte Carlo localization on an MLS map of the analytic room, with scans simulated from the
// true pose and odometry drifting as the simulator's does (2 % of distance, 1 degree per metre).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/terrain_pose.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/traversability.hpp>

#include "mapping/terrain.hpp"

namespace strata::estimation {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Isometry3d planar(double x, double y, double yaw) {
  return Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

class MclRoom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new data::AnalyticScene(data::demo_room_scene());
    map_ = new mapping::MlsMap();
    const auto dense = data::tilt_scan_directions(data::TiltScanPattern{});
    int seed = 1;
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{
             {0, 0}, {-3, -2}, {-3, 2}, {3, -2}, {3, 2}, {4.5, 0}, {-4.5, 0}, {0, 3}}) {
      mapping::insert_scan(
          *map_, data::simulate_scan(*scene_, planar(x, y, 0.3 * x) * mount(), dense, 30.0, 0.01,
                                     static_cast<std::uint64_t>(seed++)));
    }
    data::TiltScanPattern sparse;
    sparse.tilt_step = 4.0 * kDeg;
    sparse.beams = 91;
    directions_ = new std::vector<Eigen::Vector3f>(data::tilt_scan_directions(sparse));
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete map_;
    delete directions_;
  }
  static Eigen::Isometry3d mount() { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.6)); }

  std::vector<Eigen::Vector3f> scan_at(const Eigen::Isometry3d& T_world_base) {
    return data::simulate_scan(*scene_, T_world_base * mount(), *directions_, 30.0, 0.01,
                               ++scan_seed_)
        .points;
  }

  // Moves the truth by (forward, turn) and the odometry by the same, perturbed.
  void move(double forward, double turn) {
    truth_ = truth_ * planar(forward, 0.0, turn);
    std::normal_distribution<double> n(0.0, 1.0);
    const double d = forward * (1.0 + 0.02 * n(rng_));
    const double t = turn * (1.0 + 0.02 * n(rng_)) + 1.0 * kDeg * std::abs(forward) * n(rng_);
    odom_prev_ = odom_;
    odom_ = odom_ * planar(d, 0.0, t);
  }

  // Moves and predicts.
  void drive(double forward, double turn, MonteCarloLocalization& mcl) {
    move(forward, turn);
    mcl.predict(odom_prev_, odom_);
  }

  // Global localization from the truth as it stands, the robot driving 0.2 m and turning 5
  // degrees between scans: the scan (1..10) at which the estimate converged within 0.1 m and 2
  // degrees of the truth; 0 when it did not.
  int scans_to_localize(MonteCarloLocalization& mcl) {
    mcl.init_global();
    for (int k = 1; k <= 10; ++k) {
      if (k > 1) drive(0.2, 5.0 * kDeg, mcl);
      mcl.update(scan_at(truth_), mount());
      const PoseEstimate e = mcl.estimate();
      if (e.converged && error_xy(e) < 0.1 && error_yaw(e) < 2.0 * kDeg) return k;
    }
    return 0;
  }

  void expect_near_truth(const PoseEstimate& e, double xy, double yaw, const std::string& when) {
    const Eigen::Vector3d t = truth_.translation();
    EXPECT_LT(std::hypot(e.x - t.x(), e.y - t.y()), xy) << when;
    EXPECT_LT(std::abs(std::remainder(e.yaw - yaw_of(truth_), 2 * M_PI)), yaw) << when;
  }

  double error_xy(const PoseEstimate& e) const {
    return std::hypot(e.x - truth_.translation().x(), e.y - truth_.translation().y());
  }
  double error_yaw(const PoseEstimate& e) const {
    return std::abs(std::remainder(e.yaw - yaw_of(truth_), 2 * M_PI));
  }

  static data::AnalyticScene* scene_;
  static mapping::MlsMap* map_;
  static std::vector<Eigen::Vector3f>* directions_;
  Eigen::Isometry3d truth_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d odom_ = Eigen::Isometry3d::Identity(),
                    odom_prev_ = Eigen::Isometry3d::Identity();
  std::mt19937 rng_{5};
  std::uint64_t scan_seed_ = 100;
};

data::AnalyticScene* MclRoom::scene_ = nullptr;
mapping::MlsMap* MclRoom::map_ = nullptr;
std::vector<Eigen::Vector3f>* MclRoom::directions_ = nullptr;

TEST_F(MclRoom, TracksALoopWithDriftingOdometry) {
  truth_ = planar(-1.0, -1.5, 0.0);
  MonteCarloLocalization mcl(*map_, nullptr);
  mcl.init_gaussian(-1.0, -1.5, 0.0, 0.0, 0.05, 2.0 * kDeg);
  const std::vector<double> legs = {5.5, 3.5, 5.5, 3.5};
  int step = 0;
  for (double leg : legs) {
    for (int k = 0; k < static_cast<int>(leg / 0.25); ++k) {
      drive(0.25, 0.0, mcl);
      mcl.update(scan_at(truth_), mount());
      expect_near_truth(mcl.estimate(), 0.1, 2.0 * kDeg, "step " + std::to_string(++step));
    }
    drive(0.0, M_PI / 2, mcl);  // turn on the spot at the corner
    mcl.update(scan_at(truth_), mount());
    expect_near_truth(mcl.estimate(), 0.1, 2.0 * kDeg, "corner after step " + std::to_string(step));
  }
  // The odometry alone has drifted; the filter has not.
  const PoseEstimate e = mcl.estimate();
  EXPECT_FALSE(mcl.recovering());
  EXPECT_TRUE(e.converged);
  EXPECT_NEAR(e.T_world_base.translation().z(), 0.0, 0.02);  // standing on the floor
}

// The room looks alike under a half turn (walls, and a table there where a gallery is here):
// one scan of the sparse pattern tells the two apart by little. Over six seeds of the filter,
// most must find the truth within ten scans (5 do; before the global update was tempered and
// its cloud roughened, 2 did: the particle that fell nearest a fitting pose, often the mirrored
// one, took the whole cloud at the first scan, and copies of a pose some decimetres off stayed
// there).
TEST_F(MclRoom, ConvergesGloballyWithinTenScansForMostSeeds) {
  const mapping::TraversabilityMap layer = mapping::compute_traversability(*map_);
  int localized = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    truth_ = planar(3.5, -1.0, 30.0 * kDeg);
    MclParams p;
    p.seed = seed;
    MonteCarloLocalization mcl(*map_, &layer, p);
    const int at = scans_to_localize(mcl);
    if (at == 0) continue;
    ++localized;
    // It stays localized while tracking with the tracking particle count.
    for (int k = 0; k < 5; ++k) {
      drive(0.2, -5.0 * kDeg, mcl);
      mcl.update(scan_at(truth_), mount());
    }
    expect_near_truth(mcl.estimate(), 0.1, 2.0 * kDeg,
                      "after tracking, seed " + std::to_string(seed));
    EXPECT_EQ(mcl.particles().size(), 1000u) << "seed " << seed;
  }
  EXPECT_GE(localized, 4) << "of 6 seeds";
}

TEST_F(MclRoom, RecoversFromKidnapping) {
  const mapping::TraversabilityMap layer = mapping::compute_traversability(*map_);
  truth_ = planar(-1.0, -1.5, 0.0);
  MonteCarloLocalization mcl(*map_, &layer);
  mcl.init_gaussian(-1.0, -1.5, 0.0, 0.0, 0.05, 2.0 * kDeg);
  for (int k = 0; k < 5; ++k) {
    drive(0.2, 0.0, mcl);
    mcl.update(scan_at(truth_), mount());
  }
  expect_near_truth(mcl.estimate(), 0.1, 2.0 * kDeg, "before the kidnapping");
  truth_ = planar(3.5, 1.0, 150.0 * kDeg);  // carried away; the odometry knows nothing
  bool detected = false;
  for (int k = 0; k < 15; ++k) {
    drive(0.15, 3.0 * kDeg, mcl);
    mcl.update(scan_at(truth_), mount());
    detected |= mcl.recovering();
  }
  EXPECT_TRUE(detected);
  expect_near_truth(mcl.estimate(), 0.1, 2.0 * kDeg, "after recovery");
}

// Where the ground bends (a ramp's foot or crest, a bump the map is too coarse for) the robot
// stands pitched over terrain the map shows level. Its measured tilt (an IMU's roll and pitch)
// stands the particles' sensors right; the level terrain would pitch every laser line 8 degrees
// off and the filter would turn and slide the estimate to make them fit.
TEST_F(MclRoom, TracksARobotPitchedOverLevelTerrainWithItsMeasuredTilt) {
  const Eigen::Matrix3d pitched =
      Eigen::AngleAxisd(-8.0 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  truth_ = planar(-1.0, -1.5, 0.0);
  MonteCarloLocalization mcl(*map_, nullptr);
  mcl.init_gaussian(-1.0, -1.5, 0.0, 0.0, 0.05, 2.0 * kDeg);
  for (int step = 1; step <= 16; ++step) {
    drive(0.25, step % 4 == 0 ? 10.0 * kDeg : 0.0, mcl);
    Eigen::Isometry3d tilted = truth_;
    tilted.linear() = truth_.linear() * pitched;
    mcl.update(scan_at(tilted), mount(), pitched);
    expect_near_truth(mcl.estimate(), 0.05, 1.0 * kDeg, "step " + std::to_string(step));
  }
}

TEST(TerrainPose, FollowsARampsHeightAndPitch) {
  const mapping::MlsMap ramp = mapping::test::terrain(0, 40, 0, 20, [](int x, int) {
    return std::vector<mapping::Patch>{
        mapping::test::surface_patch(mapping::test::ramp_height(x, -50, 10.0))};
  });
  const auto T = pose_on_terrain(ramp, 2.05, 1.05, 0.0, 1.0);
  ASSERT_TRUE(T);
  EXPECT_NEAR(T->translation().z(), mapping::test::ramp_height(20, -50, 10.0), 1e-5);
  const double pitch = std::asin(T->linear()(2, 0));  // x axis rises with the ramp
  EXPECT_NEAR(pitch, 10.0 * kDeg, 1e-4);
  const auto side = pose_on_terrain(ramp, 2.05, 1.05, M_PI / 2, 1.0);  // across the ramp: rolled
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->linear()(2, 0), 0.0, 1e-9);
  EXPECT_NEAR(std::acos(side->linear()(2, 2)), 10.0 * kDeg, 1e-4);
  EXPECT_FALSE(pose_on_terrain(ramp, 50.0, 1.0, 0.0, 0.0));
}

TEST(TerrainPose, FollowsARampOfVerticalPatches) {
  // A plank seen from above and below: each cell one patch spanning its top and underside,
  // 0.2 m, so vertical. Its tops are the ground the robot stands on.
  const mapping::MlsMap plank = mapping::test::terrain(0, 40, 0, 20, [](int x, int) {
    const float top = mapping::test::ramp_height(x, -50, 14.0);
    return std::vector<mapping::Patch>{mapping::test::wall_patch(top - 0.2f, top)};
  });
  const auto T = pose_on_terrain(plank, 2.05, 1.05, 0.0, 1.7);
  ASSERT_TRUE(T);
  EXPECT_NEAR(T->translation().z(), mapping::test::ramp_height(20, -50, 14.0), 1e-5);
  EXPECT_NEAR(std::asin(T->linear()(2, 0)), 14.0 * kDeg, 1e-4);
}

TEST(MclCandidates, StandOnADeckOfVerticalPatchesWhereTraversabilityPassesIt) {
  // Ground at 0 around a deck resting on its abutment: each deck cell one patch from 0 to its
  // top at 1.2 m, so vertical. The traversability layer passes the deck's inner cells (their
  // tops stand level), so global localization must be able to put the robot there; without
  // the layer a vertical patch is taken for a wall.
  const auto deck = [](int x, int y) { return x >= 10 && x < 30 && y >= 10 && y < 30; };
  const mapping::MlsMap map = mapping::test::terrain(0, 40, 0, 40, [&](int x, int y) {
    return std::vector<mapping::Patch>{deck(x, y) ? mapping::test::wall_patch(0.0f, 1.2f)
                                                  : mapping::test::surface_patch(0.0f)};
  });
  const mapping::TraversabilityMap trav = mapping::compute_traversability(map);
  ASSERT_GT(trav.value({{20, 20}, 0}).value_or(0.0f), 0.0f) << "the deck's middle is traversable";

  const auto on_deck = [](const std::vector<Eigen::Vector3f>& candidates) {
    std::size_t n = 0;
    for (const Eigen::Vector3f& c : candidates) n += std::abs(c.z() - 1.2f) < 1e-4f;
    return n;
  };
  const MonteCarloLocalization with_layer(map, &trav);
  EXPECT_GT(on_deck(with_layer.candidates()), 100u);
  const MonteCarloLocalization without_layer(map, nullptr);
  EXPECT_EQ(on_deck(without_layer.candidates()), 0u);
  EXPECT_GT(without_layer.candidates().size(), 1000u);  // the ground around it
}

}  // namespace
}  // namespace strata::estimation
