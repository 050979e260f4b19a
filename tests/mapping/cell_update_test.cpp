#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <strata/mapping/cell_update.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/patch_math.hpp>

#include "mapping/scenes.hpp"

namespace strata::mapping {
namespace {

TEST(Kalman, MatchesTheClosedForm) {
  const Gaussian1 g = kalman_update(1.0, 0.04, 1.3, 0.01);
  EXPECT_DOUBLE_EQ(g.mean, (0.01 * 1.0 + 0.04 * 1.3) / 0.05);
  EXPECT_DOUBLE_EQ(g.variance, 0.04 * 0.01 / 0.05);
}

TEST(Kalman, SequenceOfInsertsIsTheInverseVarianceWeightedMean) {
  const MlsParams params;
  std::vector<Patch> cell;
  const std::vector<float> z = {0.010f, -0.005f, 0.002f, 0.008f, -0.001f};
  const std::vector<float> var = {1e-4f, 4e-4f, 2e-4f, 1e-4f, 9e-4f};
  double wsum = 0, wz = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    ASSERT_TRUE(insert_height(cell, z[i], var[i], params));
    wsum += 1.0 / var[i];
    wz += z[i] / var[i];
  }
  ASSERT_EQ(cell.size(), 1u);
  EXPECT_NEAR(cell[0].mean, wz / wsum, 1e-6);
  EXPECT_NEAR(cell[0].variance, 1.0 / wsum, 1e-9);
  EXPECT_FALSE(cell[0].is_vertical());
  EXPECT_EQ(cell[0].count, 5);
}

TEST(Entropy, IsTheGaussianEntropy) {
  // Paper eq. 2: H = 0.5 log(2 pi e sigma^2). sigma = 0.05 m gives -1.57679 nat.
  EXPECT_NEAR(patch_entropy(0.05 * 0.05), 0.5 * std::log(2 * M_PI * M_E * 0.0025), 1e-15);
  EXPECT_NEAR(patch_entropy(0.05 * 0.05), -1.576794, 1e-6);
  // Halving the variance lowers the entropy by 0.5 log 2.
  EXPECT_NEAR(patch_entropy(0.01) - patch_entropy(0.005), 0.5 * std::log(2.0), 1e-12);
}

TEST(CellUpdate, OutlierWithinThresholdKeepsAHorizontalPatchAndStillLowersVariance) {
  const MlsParams params;
  std::vector<Patch> cell;
  for (int i = 0; i < 10; ++i) insert_height(cell, 0.0f, 1e-4f, params);
  const float before = cell[0].variance;
  insert_height(cell, 0.06f, 1e-4f, params);  // 6 sigma off, within the 0.1 m threshold
  ASSERT_EQ(cell.size(), 1u);
  EXPECT_FALSE(cell[0].is_vertical());
  EXPECT_LT(cell[0].variance, before);
  EXPECT_GT(cell[0].mean, 0.0f);
  EXPECT_LT(cell[0].mean, 0.01f);  // moved, but far less than a plain update would
}

TEST(CellUpdate, ATopSeenOnlyFromBelowIsMarkedUntilASensorAboveSeesIt) {
  // A deck's underside at 1.2 m over the road, seen from a sensor on the road (below both the
  // underside and the deck's top), then its top at 1.4 m seen from the ramp above it.
  const MlsParams params;
  std::vector<Patch> cell;
  insert_height(cell, 0.0f, 1e-4f, params, /*from_above=*/true);
  insert_height(cell, 1.2f, 1e-4f, params, /*from_above=*/false);
  ASSERT_EQ(cell.size(), 2u);
  EXPECT_FALSE(cell[0].top_seen_from_below());
  EXPECT_TRUE(cell[1].top_seen_from_below());
  insert_height(cell, 1.2f, 1e-4f, params, /*from_above=*/false);  // more of the same
  EXPECT_TRUE(cell[1].top_seen_from_below());
  insert_height(cell, 1.4f, 1e-4f, params, /*from_above=*/true);  // the top, from above
  ASSERT_EQ(cell.size(), 2u);
  EXPECT_TRUE(cell[1].is_vertical());  // top and underside: one slab 0.2 m deep
  EXPECT_FALSE(cell[1].top_seen_from_below());
  insert_height(cell, 1.2f, 1e-4f, params, /*from_above=*/false);  // the underside again
  EXPECT_FALSE(cell[1].top_seen_from_below());
  // Something on the deck seen from below raises the top: what is on top is unknown again.
  insert_height(cell, 1.6f, 1e-4f, params, /*from_above=*/false);
  EXPECT_TRUE(cell[1].top_seen_from_below());
  // A merge keeps the upper patch's mark: the road's top seen from above says nothing of it.
  std::vector<Patch> low;
  insert_height(low, 0.0f, 1e-4f, params, true);
  insert_height(low, 0.5f, 1e-4f, params, false);
  insert_height(low, 0.25f, 1e-4f, params, true);  // within the gap of both: they join
  ASSERT_EQ(low.size(), 1u);
  EXPECT_TRUE(low[0].top_seen_from_below());
}

TEST(CellUpdate, PatchesBetweenTwoLevelsMergeIntoOneVertical) {
  const MlsParams params;
  std::vector<Patch> cell;
  insert_height(cell, 0.0f, 1e-4f, params);
  insert_height(cell, 0.5f, 1e-4f, params);
  ASSERT_EQ(cell.size(), 2u);
  insert_height(cell, 0.25f, 1e-4f, params);  // within gap of both: the spans join
  ASSERT_EQ(cell.size(), 1u);
  EXPECT_TRUE(cell[0].is_vertical());
  EXPECT_FLOAT_EQ(cell[0].mean, 0.5f);
  EXPECT_NEAR(cell[0].depth, 0.5f, 1e-6f);
  EXPECT_EQ(cell[0].count, 3);
}

TEST(CellUpdate, FullCellDropsNewLevels) {
  MlsParams params;
  std::vector<Patch> cell;
  for (int i = 0; i < kMaxPatchesPerCell; ++i) {
    ASSERT_TRUE(insert_height(cell, static_cast<float>(i), 1e-4f, params));
  }
  EXPECT_FALSE(insert_height(cell, 1000.0f, 1e-4f, params));
  EXPECT_TRUE(insert_height(cell, 3.0f, 1e-4f, params));  // an existing level still updates
}

// --- Whole scans: the behaviours DESIGN.md section 2 requires. ---

TEST(MlsBehaviour, FlatFloorGivesOneHorizontalPatchPerCellWhoseVarianceFalls) {
  MlsMap map;
  const auto floor = test::flat(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f);
  std::vector<float> last_variance;
  for (int scan = 0; scan < 5; ++scan) {
    insert_scan(map, test::scan_from_world(floor, {0, 0, 1}));
    std::vector<float> variance;
    std::size_t cells = 0;
    map.for_each_cell([&](CellIndex, PatchRange patches) {
      ++cells;
      ASSERT_EQ(patches.size(), 1);
      EXPECT_FALSE(patches[0].is_vertical());
      EXPECT_NEAR(patches[0].mean, 0.0f, 1e-6f);
    });
    EXPECT_EQ(cells, 400u);  // 2 m x 2 m at 0.1 m
    for (int x = -10; x < 10; ++x) {
      for (int y = -10; y < 10; ++y) variance.push_back(map.patches({x, y})[0].variance);
    }
    if (!last_variance.empty()) {
      for (std::size_t i = 0; i < variance.size(); ++i) EXPECT_LT(variance[i], last_variance[i]);
    }
    last_variance = variance;
  }
}

TEST(MlsBehaviour, NoisyFloorStaysOneHorizontalPatchPerCell) {
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  MlsMap map;
  for (int scan = 0; scan < 3; ++scan) {
    auto floor = test::flat(0.0f, 3.0f, -1.0f, 1.0f, 0.0f, 0.02f);
    for (auto& p : floor) p.z() += noise(rng);
    insert_scan(map, test::scan_from_world(floor, {1.5, 0, 1}));
  }
  map.for_each_cell([&](CellIndex, PatchRange patches) {
    ASSERT_EQ(patches.size(), 1);
    EXPECT_FALSE(patches[0].is_vertical());
    EXPECT_NEAR(patches[0].mean, 0.0f, 0.01f);
  });
}

TEST(MlsBehaviour, WallGivesOneVerticalPatchAsDeepAsTheWall) {
  MlsMap map;
  auto pts = test::wall_x(2.05f, -0.5f, 0.5f, 0.0f, 2.5f);
  std::shuffle(pts.begin(), pts.end(), std::mt19937(4));  // order must not matter
  insert_scan(map, test::scan_from_world(pts, {0, 0, 1}));
  for (int y = -5; y < 5; ++y) {
    const PatchRange patches = map.patches({20, y});
    ASSERT_EQ(patches.size(), 1) << "cell y " << y;
    EXPECT_TRUE(patches[0].is_vertical());
    EXPECT_NEAR(patches[0].mean, 2.5f, 0.02f);
    EXPECT_NEAR(patches[0].depth, 2.5f, map.resolution());
  }
}

TEST(MlsBehaviour, BridgeGivesGroundAndDeckUnderTheDeck) {
  MlsMap map;
  std::vector<Eigen::Vector3f> pts = test::flat(-2.0f, 2.0f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::flat(-0.5f, 0.5f, -1.0f, 1.0f, 2.5f));  // deck, seen from below
  insert_scan(map, test::scan_from_world(pts, {-1.5, 0, 0.5}));
  const PatchRange under = map.patches(map.cell_at(0.05, 0.05));
  ASSERT_EQ(under.size(), 2);
  EXPECT_NEAR(under[0].mean, 0.0f, 1e-5f);
  EXPECT_NEAR(under[1].mean, 2.5f, 1e-5f);
  EXPECT_FALSE(under[0].is_vertical());
  EXPECT_FALSE(under[1].is_vertical());
  EXPECT_EQ(map.patches(map.cell_at(-1.5, 0.0)).size(), 1);
}

TEST(MlsBehaviour, TableGivesFloorAndTop) {
  MlsMap map;
  std::vector<Eigen::Vector3f> pts = test::flat(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::flat(-0.4f, 0.4f, -0.3f, 0.3f, 0.75f));
  insert_scan(map, test::scan_from_world(pts, {-2, 0, 1.2}));
  const PatchRange patches = map.patches(map.cell_at(0.05, 0.05));
  ASSERT_EQ(patches.size(), 2);
  EXPECT_NEAR(patches[0].mean, 0.0f, 1e-5f);
  EXPECT_NEAR(patches[1].mean, 0.75f, 1e-5f);
}

}  // namespace
}  // namespace strata::mapping
