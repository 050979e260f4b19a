#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <strata/mapping/insert_scan.hpp>

#include "mapping/scenes.hpp"

namespace strata::mapping {
namespace {

TEST(InsertScan, NonFinitePointsAreDroppedAndCounted) {
  MlsMap map;
  auto pts = test::flat(0.0f, 1.0f, 0.0f, 1.0f, 0.0f, 0.1f);  // 100 points
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  pts.emplace_back(nan, 0.0f, 0.0f);
  pts.emplace_back(0.0f, inf, 0.0f);
  pts.emplace_back(0.0f, 0.0f, -inf);
  const InsertStats s = insert_scan(map, test::scan_from_world(pts));
  EXPECT_EQ(s.dropped_nonfinite, 3u);
  EXPECT_EQ(s.inserted, 100u);
  EXPECT_EQ(map.patch_count(), 100u);
}

TEST(InsertScan, AbsurdCoordinatesAreRejectedAndTheMapIsUnchanged) {
  MlsMap map;
  insert_scan(map, test::scan_from_world(test::flat(0.0f, 1.0f, 0.0f, 1.0f, 0.0f)));
  const MlsMap before = map;
  auto pts = test::flat(2.0f, 3.0f, 0.0f, 1.0f, 0.0f);
  pts.emplace_back(2e6f, 0.0f, 0.0f);
  try {
    insert_scan(map, test::scan_from_world(pts));
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2e+06"), std::string::npos) << e.what();
  }
  EXPECT_EQ(map, before);
}

TEST(InsertScan, ASurfaceAboveTheSensorIsMarkedAsSeenFromBelow) {
  // From a sensor 0.5 m up: the road below it and a deck's underside 1.2 m up over the same
  // cells; from a sensor 2 m up the deck's top at 1.4 m.
  MlsMap map;
  auto below = test::flat(0.0f, 1.0f, 0.0f, 1.0f, 0.0f, 0.1f);
  const auto underside = test::flat(0.0f, 1.0f, 0.0f, 1.0f, 1.2f, 0.1f);
  below.insert(below.end(), underside.begin(), underside.end());
  insert_scan(map, test::scan_from_world(below, {3.0, 0.5, 0.5}));
  const PatchRange cell = map.patches(map.cell_at(0.55, 0.55));
  ASSERT_EQ(cell.size(), 2);
  EXPECT_FALSE(cell[0].top_seen_from_below());
  EXPECT_TRUE(cell[1].top_seen_from_below());
  insert_scan(
      map, test::scan_from_world(test::flat(0.0f, 1.0f, 0.0f, 1.0f, 1.4f, 0.1f), {3.0, 0.5, 2.0}));
  EXPECT_FALSE(map.patches(map.cell_at(0.55, 0.55))[1].top_seen_from_below());
}

TEST(InsertScan, EmptyScanIsANoOp) {
  MlsMap map;
  const InsertStats s = insert_scan(map, data::Scan{});
  EXPECT_EQ(s.inserted, 0u);
  EXPECT_EQ(map.patch_count(), 0u);
  EXPECT_EQ(map.tile_count(), 0u);
}

TEST(InsertScan, RangeLimitsDropPointsByDistanceFromTheSensor) {
  MlsMap map;
  InsertParams p;
  p.min_range = 1.0;
  p.max_range = 2.0;
  const std::vector<Eigen::Vector3f> pts = {{0.5f, 0, 0}, {1.5f, 0, 0}, {2.0f, 0, 0}, {3.0f, 0, 0}};
  const InsertStats s = insert_scan(map, test::scan_from_world(pts), p);
  EXPECT_EQ(s.inserted, 1u);
  EXPECT_EQ(s.dropped_range, 3u);
  EXPECT_EQ(map.patches(map.cell_at(1.5, 0.0)).size(), 1);
}

TEST(InsertScan, BadParametersAndPosesAreErrors) {
  MlsMap map;
  InsertParams p;
  p.max_range = -1.0;
  EXPECT_THROW(insert_scan(map, test::scan_from_world({{1, 0, 0}}), p), std::invalid_argument);
  data::Scan s = test::scan_from_world({{1, 0, 0}});
  s.T_world_sensor.translation().x() = std::nan("");
  EXPECT_THROW(insert_scan(map, s), std::invalid_argument);
  MlsParams mp;
  mp.tile_size = 48;
  EXPECT_THROW(MlsMap{mp}, std::invalid_argument);
}

TEST(InsertScan, PointOrderDoesNotChangeTheMap) {
  std::vector<Eigen::Vector3f> pts = test::flat(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f);
  test::append(pts, test::wall_x(0.55f, -1.0f, 1.0f, 0.0f, 1.5f));
  test::append(pts, test::flat(-1.0f, 0.0f, -1.0f, 0.0f, 0.8f));
  MlsMap a, b;
  insert_scan(a, test::scan_from_world(pts, {0, 0, 2}));
  std::shuffle(pts.begin(), pts.end(), std::mt19937(1));
  insert_scan(b, test::scan_from_world(pts, {0, 0, 2}));
  EXPECT_EQ(a, b);
}

TEST(InsertScan, PoseMovesPointsAndTouchedCellsAreListedOnce) {
  MlsMap map;
  data::Scan s;
  s.T_world_sensor = Eigen::Translation3d(10.0, -20.0, 1.0) *
                     Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  s.points = {{1.05f, 0.05f, -1.0f}, {1.06f, 0.05f, -1.0f}, {2.05f, 0.05f, -1.0f}};
  const InsertStats st = insert_scan(map, s);
  // Rotated 90 degrees: sensor x points along world y, sensor y along world -x.
  EXPECT_EQ(map.patches(map.cell_at(9.95, -18.95)).size(), 1);
  EXPECT_EQ(map.patches(map.cell_at(9.95, -17.95)).size(), 1);
  ASSERT_EQ(st.delta.cells.size(), 2u);
  std::set<std::pair<int, int>> cells;
  for (CellIndex c : st.delta.cells) cells.insert({c.x, c.y});
  EXPECT_EQ(cells.size(), 2u);
  EXPECT_TRUE(cells.count({99, -190}));
  EXPECT_TRUE(cells.count({99, -180}));
}

TEST(InsertScan, NegativeCoordinatesFallInTheRightCells) {
  MlsMap map;
  insert_scan(map, test::scan_from_world({{-0.05f, -0.05f, 0.0f}, {-6.45f, 12.85f, 0.3f}}));
  EXPECT_EQ(map.patches({-1, -1}).size(), 1);
  EXPECT_EQ(map.patches({-65, 128}).size(), 1);
  EXPECT_NEAR(map.patches({-65, 128})[0].mean, 0.3f, 1e-6f);
}

}  // namespace
}  // namespace strata::mapping
