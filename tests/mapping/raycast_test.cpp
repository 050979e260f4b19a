#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/raycast.hpp>

#include "mapping/scenes.hpp"

namespace strata::mapping {
namespace {

MlsMap map_of(const std::vector<Eigen::Vector3f>& pts) {
  MlsMap map;
  insert_scan(map, test::scan_from_world(pts, {0, 0, 1}));
  return map;
}

TEST(Raycast, HitsTheFloorAtTheRightDistance) {
  const MlsMap map = map_of(test::flat(0.0f, 10.0f, -2.0f, 2.0f, 0.0f));
  const Eigen::Vector3d o(0.05, 0.05, 1.0);
  const RaycastResult r = raycast(map, o, Eigen::Vector3d(1, 0, -1));
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.hit->distance, std::sqrt(2.0), 1e-5);
  EXPECT_EQ(r.hit->cell, (CellIndex{10, 0}));
  EXPECT_EQ(r.unknown_cells, 0u);
  const RaycastResult down = raycast(map, o, Eigen::Vector3d(0, 0, -1));
  ASSERT_TRUE(down.hit);
  EXPECT_NEAR(down.hit->distance, 1.0, 1e-6);
}

TEST(Raycast, HitsAWallWhereTheRayEntersItsCell) {
  std::vector<Eigen::Vector3f> pts = test::flat(0.0f, 6.0f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::wall_x(5.05f, -1.0f, 1.0f, 0.0f, 2.5f));
  const MlsMap map = map_of(pts);
  const RaycastResult r = raycast(map, {0.05, 0.05, 1.0}, {1, 0, 0});
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.hit->cell, (CellIndex{50, 0}));
  EXPECT_TRUE(map.patches(r.hit->cell)[r.hit->patch].is_vertical());
  EXPECT_NEAR(r.hit->distance, 4.95, 1e-6);
  // Above the wall the ray goes on.
  EXPECT_FALSE(raycast(map, {0.05, 0.05, 3.0}, {1, 0, 0}, {6.0}).hit);
}

TEST(Raycast, CountsTheUnknownCellsCrossed) {
  // Known floor for x in [0, 2): cells 0..19. A level ray at 1 m from x = 0.05 over 5 m ends in
  // cell 50, so it crosses 51 cells of which 31 hold no patch.
  const MlsMap map = map_of(test::flat(0.0f, 2.0f, 0.0f, 0.1f, 0.0f));
  RaycastParams p;
  p.max_range = 5.0;
  const RaycastResult r = raycast(map, {0.05, 0.05, 1.0}, {1, 0, 0}, p);
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.unknown_cells, 31u);
  std::vector<CellIndex> cells;
  const RaycastResult walked = raycast(map, {0.05, 0.05, 1.0}, {1, 0, 0}, p, &cells);
  EXPECT_EQ(walked.unknown_cells, 31u);
  ASSERT_EQ(cells.size(), 31u);
  for (int i = 0; i < 31; ++i)
    EXPECT_EQ(cells[static_cast<std::size_t>(i)], (CellIndex{20 + i, 0}));
  // Going the other way every cell is unknown but the start cell.
  const RaycastResult back = raycast(map, {0.05, 0.05, 1.0}, {-1, 0, 0}, p);
  EXPECT_EQ(back.unknown_cells, 50u);
  // A diagonal walk over an empty map crosses |dx| + |dy| + 1 cells.
  const RaycastResult empty = raycast(MlsMap{}, {0.05, 0.05, 1.0}, {3, 4, 0}, p);
  EXPECT_EQ(empty.unknown_cells, 30u + 40u + 1u);
}

TEST(Raycast, PassesUnderABridgeDeckAndHitsItFromAbove) {
  std::vector<Eigen::Vector3f> pts = test::flat(0.0f, 10.0f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::flat(3.0f, 5.0f, -1.0f, 1.0f, 2.5f));  // deck
  test::append(pts, test::wall_x(8.05f, -1.0f, 1.0f, 0.0f, 2.0f));
  const MlsMap map = map_of(pts);
  ASSERT_EQ(map.patches(map.cell_at(4.0, 0.0)).size(), 2);
  const RaycastResult under = raycast(map, {0.05, 0.05, 1.0}, {1, 0, 0});
  ASSERT_TRUE(under.hit);
  EXPECT_EQ(under.hit->cell.x, 80);  // the wall beyond the bridge, not the deck
  const RaycastResult onto = raycast(map, {4.05, 0.05, 5.0}, {0, 0, -1});
  ASSERT_TRUE(onto.hit);
  EXPECT_EQ(onto.hit->patch, 1);
  EXPECT_NEAR(onto.hit->distance, 2.5, 1e-5);
  const RaycastResult between = raycast(map, {4.05, 0.05, 1.0}, {0, 0, -1});
  ASSERT_TRUE(between.hit);
  EXPECT_EQ(between.hit->patch, 0);
  EXPECT_NEAR(between.hit->distance, 1.0, 1e-5);
}

TEST(Raycast, AWallWhoseFootWasHiddenStandsOnTheGround) {
  // The floor ends short of a wall measured only from 0.35 m up (a bench hid its foot); behind
  // the wall nothing is known. A ray skimming the floor reaches the wall's cell at 0.15 m.
  std::vector<Eigen::Vector3f> pts = test::flat(-1.0f, 1.5f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::wall_x(1.55f, -1.0f, 1.0f, 0.35f, 2.0f));
  const MlsMap map = map_of(pts);
  const CellIndex wall{15, 0};
  ASSERT_EQ(map.patches(wall).size(), 1);
  ASSERT_TRUE(map.patches(wall)[0].is_vertical());
  ASSERT_NEAR(map.patches(wall)[0].bottom(), 0.35, 0.02);
  const Eigen::Vector3d o(0.05, 0.05, 0.3), d(1.0, 0.0, -0.1);
  const RaycastResult r = raycast(map, o, d);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.hit->cell, wall);
  EXPECT_EQ(r.unknown_cells, 0u);
  // Taken at its measured bottom, the wall lets the ray under it into the unknown behind.
  RaycastParams bare;
  bare.vertical_foot = 0.0;
  const RaycastResult under = raycast(map, o, d, bare);
  EXPECT_FALSE(under.hit);
  EXPECT_GT(under.unknown_cells, 10u);
  // Over a known floor the wall is no cell's lowest patch: a ray passes beneath an overhang.
  std::vector<Eigen::Vector3f> deck = test::flat(-1.0f, 4.0f, -1.0f, 1.0f, 0.0f);
  test::append(deck, test::wall_x(1.55f, -1.0f, 1.0f, 0.35f, 2.0f));
  const MlsMap over = map_of(deck);
  ASSERT_EQ(over.patches(wall).size(), 2);
  const RaycastResult beneath = raycast(over, o, d);
  ASSERT_TRUE(beneath.hit);
  EXPECT_EQ(beneath.hit->cell.x, 30);  // the floor beyond (z = 0 at x = 3.05), not the overhang
  EXPECT_EQ(beneath.hit->patch, 0);
  RaycastParams bad;
  bad.vertical_foot = -0.1;
  EXPECT_THROW(raycast(map, o, d, bad), std::invalid_argument);
}

TEST(Raycast, HitsATableTopFromBelowAtItsUnderside) {
  std::vector<Eigen::Vector3f> pts = test::flat(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::flat(0.5f, 1.0f, -1.0f, 1.0f, 0.75f));
  const MlsMap map = map_of(pts);
  RaycastParams p;
  p.horizontal_thickness = 0.05;
  const RaycastResult r = raycast(map, {0.55, 0.05, 0.3}, {1, 0, 1}, p);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.hit->patch, 1);
  EXPECT_NEAR(r.hit->distance, (0.70 - 0.3) * std::sqrt(2.0), 1e-5);
}

TEST(Raycast, AgreesWithAFineMarchOnRandomRays) {
  std::vector<Eigen::Vector3f> pts =
      test::surface(-3.0f, 3.0f, -3.0f, 3.0f, 0.05f,
                    [](float x, float y) { return 0.3f * std::sin(x) * std::cos(y); });
  test::append(pts, test::wall_x(1.55f, -3.0f, 3.0f, -0.5f, 1.5f));
  test::append(pts, test::flat(-2.0f, 0.0f, -1.0f, 1.0f, 1.4f));
  const MlsMap map = map_of(pts);
  const RaycastParams params{5.0, 0.05, true};
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d o(u(rng) * 2.0, u(rng) * 2.0, 0.9 + 0.3 * u(rng));
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng) - 0.3).normalized();
    const RaycastResult r = raycast(map, o, d, params);
    // March in 1 mm steps and find the first point inside a patch's span.
    std::optional<double> march;
    for (double t = 0.0; t <= params.max_range && !march; t += 0.001) {
      const Eigen::Vector3d p = o + t * d;
      const PatchRange patches = map.patches(map.cell_at(p.x(), p.y()));
      for (int i = 0; i < patches.size(); ++i) {
        // Solid from the slab thickness below the lowest point measured; a cell's lowest
        // vertical patch (the wall) reaches vertical_foot further down.
        const Patch& q = patches[i];
        const double foot = i == 0 && q.is_vertical() ? params.vertical_foot : 0.0;
        const double bottom = q.bottom() - params.horizontal_thickness - foot;
        if (p.z() <= q.mean && p.z() >= bottom) march = t;
      }
    }
    ASSERT_EQ(r.hit.has_value(), march.has_value()) << "ray " << k;
    if (r.hit) {
      ++hits;
      EXPECT_NEAR(r.hit->distance, *march, 0.002) << "ray " << k;
    }
    RaycastParams quick = params;
    quick.count_unknown = false;
    const RaycastResult q = raycast(map, o, d, quick);
    ASSERT_EQ(q.hit.has_value(), r.hit.has_value());
    if (q.hit) {
      EXPECT_DOUBLE_EQ(q.hit->distance, r.hit->distance);
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(Raycast, BadInputIsAnError) {
  const MlsMap map;
  EXPECT_THROW(raycast(map, {0, 0, 0}, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(raycast(map, {std::nan(""), 0, 0}, {1, 0, 0}), std::invalid_argument);
  RaycastParams p;
  p.max_range = -1;
  EXPECT_THROW(raycast(map, {0, 0, 0}, {1, 0, 0}, p), std::invalid_argument);
}

}  // namespace
}  // namespace strata::mapping
