#include <gtest/gtest.h>

#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/neighbours.hpp>

#include "mapping/scenes.hpp"

namespace strata::mapping {
namespace {

TEST(Neighbours, InteriorFloorPatchHasEight) {
  MlsMap map;
  insert_scan(map, test::scan_from_world(test::flat(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f), {0, 0, 1}));
  EXPECT_EQ(neighbour_count(map, {{0, 0}, 0}), 8);
  EXPECT_EQ(neighbour_count(map, {{-10, -10}, 0}), 3);  // corner of the known floor
}

TEST(Neighbours, DeckAndRoadAreNotNeighbours) {
  MlsMap map;
  std::vector<Eigen::Vector3f> pts = test::flat(-2.0f, 2.0f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::flat(-0.5f, 0.5f, -1.0f, 1.0f, 2.5f));
  insert_scan(map, test::scan_from_world(pts, {-1.5, 0, 0.5}));
  const CellIndex under = map.cell_at(0.05, 0.05);
  for (const auto& n : neighbours8(map, {under, 1})) {  // the deck
    ASSERT_TRUE(n);
    EXPECT_EQ(n->index, 1);
    EXPECT_NEAR(map.patches(n->cell)[n->index].mean, 2.5f, 1e-5f);
  }
  // At the deck's edge the deck continues on one side only; the road is not taken instead.
  const CellIndex edge = map.cell_at(0.45, 0.05);
  const auto nb = neighbours8(map, {edge, 1});
  EXPECT_FALSE(nb[0]);  // +x: only road there, 2.5 m lower
  EXPECT_TRUE(nb[4]);   // -x: deck
  for (const auto& n : neighbours8(map, {edge, 0})) EXPECT_TRUE(n && n->index == 0);
}

TEST(Neighbours, StepsAboveTheLimitSeparateLevels) {
  MlsMap map;
  std::vector<Eigen::Vector3f> pts = test::flat(-1.0f, 0.0f, -0.5f, 0.5f, 0.0f);
  test::append(pts, test::flat(0.0f, 0.5f, -0.5f, 0.5f, 0.2f));
  test::append(pts, test::flat(0.5f, 1.0f, -0.5f, 0.5f, 0.9f));
  insert_scan(map, test::scan_from_world(pts, {0, 0, 2}));
  EXPECT_TRUE(neighbour_in(map, map.patches({-1, 0})[0], {0, 0}));  // 0.2 m step
  EXPECT_FALSE(neighbour_in(map, map.patches({4, 0})[0], {5, 0}));  // 0.7 m step
}

}  // namespace
}  // namespace strata::mapping
