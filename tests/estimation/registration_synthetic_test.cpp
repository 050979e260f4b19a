// Registration with known truth: the analytic demo room scanned with the tilting-laser pattern,
// registered to itself under a known perturbation (both directions) and to an MLS map built from
// another scan; plus the failure verdicts (single plane, empty input).

#include <gtest/gtest.h>

#include <random>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/register_scan_to_map.hpp>
#include <strata/estimation/register_scans.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <vector>

#include "estimation/registration_helpers.hpp"
#include "mapping/terrain.hpp"

namespace strata::estimation {
namespace {

using test::make_pose;
using test::pose_error;
constexpr double kDeg = M_PI / 180.0;

// Two noisy scans of the demo room, 0.4 m apart, downsampled to 0.1 m.
class RoomScans : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data::TiltScanPattern pattern;
    pattern.tilt_step = 2.0 * kDeg;
    const auto dirs = data::tilt_scan_directions(pattern);
    const auto scene = data::demo_room_scene();
    T_world_a_ = new Eigen::Isometry3d(make_pose(0.0, 0.0, 0.6, 0, 0, 0));
    T_world_b_ = new Eigen::Isometry3d(make_pose(0.4, -0.2, 0.6, 0, 0, 10 * kDeg));
    scan_a_ = new data::Scan(data::simulate_scan(scene, *T_world_a_, dirs, 30.0, 0.01, 1));
    scan_b_ = new data::Scan(data::simulate_scan(scene, *T_world_b_, dirs, 30.0, 0.01, 2));
    PreprocessParams p;
    p.min_range = 0.3;
    p.voxel_size = 0.1;
    a_ = new std::vector<Eigen::Vector3f>(preprocess(scan_a_->points, p).points);
    b_ = new std::vector<Eigen::Vector3f>(preprocess(scan_b_->points, p).points);
  }
  static void TearDownTestSuite() {
    delete T_world_a_;
    delete T_world_b_;
    delete scan_a_;
    delete scan_b_;
    delete a_;
    delete b_;
  }
  static Eigen::Isometry3d *T_world_a_, *T_world_b_;
  static data::Scan *scan_a_, *scan_b_;
  static std::vector<Eigen::Vector3f>*a_, *b_;
};
Eigen::Isometry3d *RoomScans::T_world_a_, *RoomScans::T_world_b_;
data::Scan *RoomScans::scan_a_, *RoomScans::scan_b_;
std::vector<Eigen::Vector3f>*RoomScans::a_, *RoomScans::b_;

void expect_pose_near(const RegistrationResult& r, const Eigen::Isometry3d& T_true, double tol_m,
                      double tol_deg, double min_inliers = 0.8) {
  ASSERT_TRUE(r.ok()) << to_string(r.failure) << ": " << r.reason;
  const test::PoseError e = pose_error(T_true, r.T_target_source);
  EXPECT_LT(e.translation_m, tol_m);
  EXPECT_LT(e.rotation_deg, tol_deg);
  EXPECT_GT(r.inlier_ratio, min_inliers);
  EXPECT_GT(r.conditioning, 1e-3);
  EXPECT_TRUE(r.covariance.allFinite());
  EXPECT_GT(r.covariance.diagonal().minCoeff(), 0.0);
}

// A scan registered to a second scan of the room from a pose 0.4 m and 10 degrees away, from
// the identity; then the other way round, which must give the inverse.
TEST_F(RoomScans, ScanToScanForwardAndInverse) {
  const Eigen::Isometry3d T_a_b = T_world_a_->inverse() * *T_world_b_;
  for (CoarseMethod m : {CoarseMethod::icp, CoarseMethod::gicp}) {
    RegistrationParams params;
    params.coarse.method = m;
    expect_pose_near(register_scans(*b_, *a_, Eigen::Isometry3d::Identity(), params), T_a_b, 0.02,
                     0.3);
    expect_pose_near(register_scans(*a_, *b_, Eigen::Isometry3d::Identity(), params),
                     T_a_b.inverse(), 0.02, 0.3);
  }
}

// A scan registered to itself (different noise) under random perturbations of up to 0.5 m and
// 10 degrees must return the perturbation.
TEST_F(RoomScans, RecoversRandomPerturbations) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Isometry3d T_noise =
        make_pose(0.5 * u(rng), 0.5 * u(rng), 0.2 * u(rng), 3 * kDeg * u(rng), 3 * kDeg * u(rng),
                  10 * kDeg * u(rng));
    std::vector<Eigen::Vector3f> moved;
    for (const auto& p : *a_) moved.push_back((T_noise.inverse() * p.cast<double>()).cast<float>());
    expect_pose_near(register_scans(moved, *a_, Eigen::Isometry3d::Identity()), T_noise, 0.01, 0.2);
  }
}

// Scan b against an MLS map built from scan a, from its true pose offset by 0.3 m, 0.2 m,
// 0.05 m and 5 degrees of yaw: the refinement uses the floor, ceiling and table heights and the
// room's walls. Walls are known to the 0.1 m cell only, hence the looser tolerance.
TEST_F(RoomScans, ScanToMapRecoversAKnownOffset) {
  mapping::MlsMap map;
  mapping::InsertParams ip;
  ip.min_range = 0.3;
  mapping::insert_scan(map, *scan_a_, ip);
  const Eigen::Isometry3d T_offset = make_pose(0.3, 0.2, 0.05, 0, 0, 5 * kDeg);
  const RegistrationResult r = register_scan_to_map(*b_, map, *T_world_b_ * T_offset);
  // Scan b sees surfaces that a did not (a's occlusions): fewer inliers than scan to scan.
  expect_pose_near(r, *T_world_b_, 0.04, 0.5, 0.6);
  const test::PoseError e = pose_error(*T_world_b_, r.T_target_source);
  std::printf("  scan to map: %.4f m %.4f deg, inliers %.3f\n", e.translation_m, e.rotation_deg,
              r.inlier_ratio);
}

// A deck seen from above and below is one vertical patch per cell, [1.3, 1.5] m, beside two
// walls on the floor along x = 0 and y = 0. A scan of the deck's top and the walls' faces (no
// floor), registered from 0.1 m too high and a few centimetres and a degree off: the deck's top
// holds the height (a vertical patch is judged by its top, as traversability judges it), the
// walls the rest. Measured against the walls alone, nothing would hold the height.
TEST(RegistrationOnSlabs, TheTopOfAVerticalPatchHoldsTheHeight) {
  const mapping::MlsMap map = mapping::test::terrain(0, 70, 0, 70, [](int x, int y) {
    using mapping::test::wall_patch;
    if (x == 0 || y == 0) return std::vector<mapping::Patch>{wall_patch(0.0f, 3.0f)};
    if (x < 10 || y < 10) return std::vector<mapping::Patch>{mapping::test::surface_patch(0.0f)};
    return std::vector<mapping::Patch>{wall_patch(1.3f, 1.5f)};
  });
  const Eigen::Vector3f sensor(3.5f, 3.5f, 2.0f);  // the source frame's origin, in the map
  std::vector<Eigen::Vector3f> scan;
  for (int i = 12; i < 68; ++i) {
    for (int j = 12; j < 68; j += 2) {
      scan.push_back(Eigen::Vector3f(0.1f * i + 0.03f, 0.1f * j + 0.07f, 1.5f) - sensor);
    }
  }
  for (int i = 3; i < 68; i += 2) {
    for (float z = 0.3f; z < 2.9f; z += 0.1f) {
      scan.push_back(Eigen::Vector3f(0.05f, 0.1f * i + 0.05f, z) - sensor);  // the wall at x = 0...
      scan.push_back(Eigen::Vector3f(0.1f * i + 0.05f, 0.05f, z) - sensor);  // ...and at y = 0
    }
  }
  const Eigen::Isometry3d truth(Eigen::Translation3d(sensor.cast<double>()));
  const RegistrationResult r =
      register_scan_to_map(scan, map, truth * make_pose(0.04, -0.03, 0.1, 0, 0, 1 * kDeg));
  ASSERT_TRUE(r.ok()) << to_string(r.failure) << ": " << r.reason;
  const test::PoseError e = pose_error(truth, r.T_target_source);
  EXPECT_NEAR(r.T_target_source.translation().z(), sensor.z(), 0.01);
  EXPECT_LT(e.translation_m, 0.03);
  EXPECT_LT(e.rotation_deg, 0.5);
}

// Inside a wall three cells thick every neighbour's top is level with a cell's own, but a wall
// is no slab: its mapped top is only the highest point seen of it.
TEST(RegistrationOnSlabs, AThickWallIsNoSlab) {
  const mapping::MlsMap map = mapping::test::terrain(0, 20, 0, 20, [](int x, int) {
    if (x >= 8 && x < 11) return std::vector<mapping::Patch>{mapping::test::wall_patch(0.0f, 2.5f)};
    if (x >= 14) return std::vector<mapping::Patch>{mapping::test::wall_patch(1.3f, 1.5f)};
    return std::vector<mapping::Patch>{mapping::test::surface_patch(0.0f)};
  });
  const RegistrationMapLayer layer(map);
  EXPECT_EQ(layer.slab_tops({9, 10}), nullptr);
  EXPECT_EQ(layer.slab_tops({3, 10}), nullptr);  // a horizontal patch is measured as it is
  const std::vector<float>* deck = layer.slab_tops({16, 10});
  ASSERT_NE(deck, nullptr);
  ASSERT_EQ(deck->size(), 1u);
  EXPECT_FLOAT_EQ((*deck)[0], 1.5f);
}

// A wall 0.2 m thick, x in [2.8, 3.0] m, mapped from the west only: its west face lies on a cell
// boundary, so its points filled two cells (27 and 28), and the inner one has no floor beside
// it. Room B east of it is mapped (floor, its south and north walls, 1 m of its east wall) but
// not the wall's east face. A scan from room B sees that face for the first time, 0.2 m from
// the mapped west face; registered from 0.1 m to the west, the face must not be measured
// against the west face's line (it was seen from the other side), and the east wall holds x.
// (Before the inner cell took the side of the wall around it, the scan settled 0.2 m west:
// indoor.sdf's divider between the lower rooms, seen from the door of the east one.)
TEST(RegistrationOnWalls, TheFarFaceOfAThinWallIsNotDrawnOntoTheNearOne) {
  using mapping::test::surface_patch;
  using mapping::test::wall_patch;
  const mapping::MlsMap map = mapping::test::terrain(0, 60, 0, 60, [](int x, int y) {
    if (x <= 26) return std::vector<mapping::Patch>{surface_patch(0.0f)};  // room A
    if (x == 27 || x == 28) return std::vector<mapping::Patch>{wall_patch(0.0f, 2.5f)};
    if (x == 29) return std::vector<mapping::Patch>{};  // the wall
    if (y == 0 || y == 59 || (x == 59 && y >= 25 && y < 35))
      return std::vector<mapping::Patch>{wall_patch(0.0f, 2.5f)};  // room B's
    if (x == 59) return std::vector<mapping::Patch>{};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  });
  const RegistrationMapLayer layer(map);
  for (const int x : {27, 28}) {
    const std::vector<WallLine>* walls = layer.walls({x, 30});
    ASSERT_NE(walls, nullptr) << "cell " << x;
    ASSERT_EQ(walls->size(), 1u);
    EXPECT_TRUE((*walls)[0].seen_side_known) << "cell " << x;
    EXPECT_LT((*walls)[0].n.x(), -0.9) << "cell " << x;  // seen from the west
  }

  // The scan, in the map frame at the truth: wall lines lie on the cells' centres (2.8 m, the
  // mean of cells 27 and 28; 0.05 and 5.95 m), the east face 0.2 m east of the west one.
  const Eigen::Vector3d sensor(4.5, 3.0, 0.6);
  std::vector<Eigen::Vector3f> world;
  for (int i = 31; i < 59; i += 2) {
    for (int j = 2; j < 58; j += 2) world.emplace_back(0.1f * i + 0.03f, 0.1f * j + 0.07f, 0.0f);
  }
  for (float z = 0.3f; z < 2.4f; z += 0.1f) {
    for (int j = 2; j < 58; ++j) {
      if (z > 1.05f) world.emplace_back(3.0f, 0.1f * j + 0.05f, z);  // the east face
    }
    for (int i = 31; i < 59; ++i) {
      world.emplace_back(0.1f * i + 0.05f, 0.05f, z);  // room B's south wall...
      world.emplace_back(0.1f * i + 0.05f, 5.95f, z);  // ...and north wall
    }
    for (int j = 25; j < 35; ++j) world.emplace_back(5.95f, 0.1f * j + 0.05f, z);  // east wall
  }
  const Eigen::Isometry3d truth(Eigen::Translation3d{sensor});
  const RegistrationResult r =
      test::register_seen_from(world, sensor, map, layer, {-0.1, 0.0, 0.0});
  ASSERT_TRUE(r.ok()) << to_string(r.failure) << ": " << r.reason;
  EXPECT_NEAR(r.T_target_source.translation().x(), sensor.x(), 0.02);
  EXPECT_LT(pose_error(truth, r.T_target_source).translation_m, 0.03);
}

// A wall 0.2 m thick along x (cells y = 30, 31) with a door 1 m wide (cells x = 25-34) and
// floor everywhere else: nothing but the door's jambs says where along the wall a scan is. The
// jamb cells get a line for their end face (on the cells' centres, as the wall's faces at y =
// 3.05 and 3.15 m: the ends at 2.45 and 3.55 m), and a scan from in front of the door,
// registered from 8 cm off along the wall, lands on the truth.
TEST(RegistrationOnWalls, ADoorsJambsHoldTheScanAlongItsWall) {
  using mapping::test::surface_patch;
  using mapping::test::wall_patch;
  const mapping::MlsMap map = mapping::test::terrain(0, 60, 0, 60, [](int x, int y) {
    if ((y == 30 || y == 31) && (x < 25 || x > 34))
      return std::vector<mapping::Patch>{wall_patch(0.0f, 2.5f)};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  });
  const RegistrationMapLayer layer(map);
  for (const auto& [x, outward] : {std::pair{24, 1.0}, std::pair{35, -1.0}}) {
    const std::vector<WallLine>* walls = layer.walls({x, 30});
    ASSERT_NE(walls, nullptr) << "cell " << x;
    const WallLine& end = walls->back();
    EXPECT_NEAR(end.n.x(), outward, 1e-9) << "cell " << x;
    EXPECT_TRUE(end.seen_side_known);
    EXPECT_NEAR(end.q.x(), 0.1 * x + 0.05, 1e-9) << "cell " << x;
  }
  const std::vector<WallLine>* middle = layer.walls({10, 30});
  ASSERT_NE(middle, nullptr);
  EXPECT_EQ(middle->size(), 1u);  // no end there: only the face

  const Eigen::Vector3d sensor(3.0, 1.5, 0.6);
  std::vector<Eigen::Vector3f> world;
  for (int i = 1; i < 59; i += 2) {
    for (int j = 1; j < 59; j += 2) {
      if (j < 30 || (i > 25 && i < 34))
        world.emplace_back(0.1f * i + 0.03f, 0.1f * j + 0.07f, 0.0f);
    }
  }
  for (float z = 0.3f; z < 2.4f; z += 0.1f) {
    for (int i = 0; i < 60; ++i) {
      if (i < 25 || i > 34) world.emplace_back(0.1f * i + 0.05f, 3.05f, z);  // the south face
    }
    for (const float y : {3.05f, 3.15f}) {
      world.emplace_back(2.45f, y, z);  // the jambs
      world.emplace_back(3.55f, y, z);
    }
  }
  const Eigen::Isometry3d truth(Eigen::Translation3d{sensor});
  const RegistrationResult r =
      test::register_seen_from(world, sensor, map, layer, {0.08, 0.0, 0.0});
  ASSERT_TRUE(r.ok()) << to_string(r.failure) << ": " << r.reason;
  EXPECT_NEAR(r.T_target_source.translation().x(), sensor.x(), 0.01);
  EXPECT_LT(pose_error(truth, r.T_target_source).translation_m, 0.02);
}

// A room's floor and walls, 6 x 6 m, and at its east end (x = 5.9 m) a wall seen before only
// from afar: its cells hold pieces of it at 1.2, 1.7 and 2.2 m as horizontal patches. A scan
// from the west sees the floor and that wall's lower part (0.1-0.8 m), whose points have only
// those pieces 0.4-1.1 m above them to be measured against. Registered from the truth, the pull of
// the points within max_correspondence_distance (1 m) would lift the far end and tilt the scan; the
// finishing rounds (refine.max_height_distance) leave them out, and floor and walls hold.
TEST(RegistrationOnSurfaces, PointsFarFromTheirCellsTopDoNotTiltTheScan) {
  using mapping::test::surface_patch;
  using mapping::test::wall_patch;
  const mapping::MlsMap map = mapping::test::terrain(0, 60, 0, 60, [](int x, int y) {
    if (x == 59) {
      return std::vector<mapping::Patch>{surface_patch(1.2f), surface_patch(1.7f),
                                         surface_patch(2.2f)};
    }
    if (x == 0 || y == 0 || y == 59) return std::vector<mapping::Patch>{wall_patch(0.0f, 2.5f)};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  });
  const Eigen::Vector3d sensor(1.0, 3.0, 0.5);
  std::vector<Eigen::Vector3f> world;
  for (int i = 1; i < 59; ++i) {
    for (int j = 1; j < 59; j += 2) world.emplace_back(0.1f * i + 0.05f, 0.1f * j + 0.05f, 0.0f);
  }
  for (float z = 0.3f; z < 2.4f; z += 0.1f) {
    for (int i = 1; i < 59; i += 2) {
      world.emplace_back(0.1f * i + 0.05f, 0.05f, z);  // the south wall...
      world.emplace_back(0.1f * i + 0.05f, 5.95f, z);  // ...the north wall...
      world.emplace_back(0.05f, 0.1f * i + 0.05f, z);  // ...and the west wall
    }
  }
  for (float z = 0.1f; z < 0.85f; z += 0.05f) {
    for (int j = 1; j < 59; ++j) world.emplace_back(5.92f, 0.1f * j + 0.05f, z);  // east, low
  }
  std::vector<Eigen::Vector3f> scan;
  for (const Eigen::Vector3f& w : world) scan.push_back(w - sensor.cast<float>());
  const Eigen::Isometry3d truth(Eigen::Translation3d{sensor});
  RegistrationParams params;
  params.coarse.method = CoarseMethod::none;  // as the mapping pipeline registers
  const auto tilt_deg = [&](const RegistrationResult& r) {
    return std::acos(std::min(1.0, r.T_target_source.linear()(2, 2))) * 180.0 / M_PI;
  };
  const RegistrationResult r = register_scan_to_map(scan, map, truth, params);
  ASSERT_TRUE(r.ok()) << to_string(r.failure) << ": " << r.reason;
  EXPECT_LT(tilt_deg(r), 0.05);
  EXPECT_NEAR(r.T_target_source.translation().z(), sensor.z(), 0.005);
  // Without the finishing rounds the same scan tilts (what this test guards against).
  RegistrationParams off = params;
  off.refine.max_height_distance = 0.0;
  const RegistrationResult loose = register_scan_to_map(scan, map, truth, off);
  ASSERT_TRUE(loose.ok()) << loose.reason;
  EXPECT_GT(tilt_deg(loose), 0.2);
  // Where the finishing rounds would leave too few correspondences (here: fewer than the
  // rounds before had, all but the wall's lower points), the converged pose stands.
  ASSERT_GT(loose.correspondences, 4000u);
  params.refine.subsample_points = off.refine.subsample_points = 0;  // all points throughout
  params.refine.min_correspondences = off.refine.min_correspondences =
      static_cast<int>(loose.correspondences) - 10;
  const RegistrationResult kept = register_scan_to_map(scan, map, truth, params);
  const RegistrationResult unfinished = register_scan_to_map(scan, map, truth, off);
  ASSERT_TRUE(kept.ok()) << kept.reason;
  ASSERT_TRUE(unfinished.ok()) << unfinished.reason;
  EXPECT_GT(tilt_deg(kept), 0.2);
  EXPECT_TRUE(kept.T_target_source.isApprox(unfinished.T_target_source, 1e-12));
}

TEST(RegistrationVerdict, SinglePlaneIsDegenerate) {
  std::vector<Eigen::Vector3f> plane, moved;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      plane.emplace_back(0.25f * static_cast<float>(i) - 5.0f, 0.25f * static_cast<float>(j) - 5.0f,
                         0.0f);
      moved.push_back(plane.back() + Eigen::Vector3f(0.3f, -0.2f, 0.05f));
    }
  }
  const RegistrationResult r = register_scans(moved, plane, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.failure, RegistrationFailure::degenerate) << r.reason;
  EXPECT_NE(r.reason.find("degenerate"), std::string::npos);

  // The same plane as an MLS map: a floor alone leaves x, y and yaw free.
  mapping::MlsMap map;
  data::Scan floor;
  floor.points = plane;
  mapping::insert_scan(map, floor);
  const RegistrationResult m = register_scan_to_map(moved, map, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(m.failure, RegistrationFailure::degenerate) << m.reason;
}

TEST(RegistrationVerdict, EmptyCloudsFail) {
  const std::vector<Eigen::Vector3f> none;
  const std::vector<Eigen::Vector3f> some = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  for (const RegistrationResult& r :
       {register_scans(none, some, I), register_scans(some, none, I)}) {
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.failure, RegistrationFailure::invalid_input);
    EXPECT_NE(r.reason.find("empty"), std::string::npos);
  }
  const RegistrationResult empty_map = register_scan_to_map(some, mapping::MlsMap(), I);
  EXPECT_EQ(empty_map.failure, RegistrationFailure::invalid_input);
  EXPECT_EQ(empty_map.reason, "empty map");
  Eigen::Isometry3d bad = I;
  bad.translation().x() = std::nan("");
  EXPECT_EQ(register_scans(some, some, bad).failure, RegistrationFailure::invalid_input);
}

TEST(RegistrationParamsTest, ValidateNamesTheBadValue) {
  EXPECT_EQ(validate(RegistrationParams{}), "");
  RegistrationParams p;
  p.refine.loss_scale = -1.0;
  EXPECT_NE(validate(p).find("loss_scale"), std::string::npos);
  RegistrationParams h;
  h.refine.max_height_distance = -0.1;
  EXPECT_NE(validate(h).find("max_height_distance"), std::string::npos);
  EXPECT_THROW(register_scans({{0, 0, 0}}, {{0, 0, 0}}, Eigen::Isometry3d::Identity(), p),
               std::invalid_argument);
}

}  // namespace
}  // namespace strata::estimation
