// The map's range and non-finite input: insertion, ray casting and the position checks give one
// clear line as std::invalid_argument instead of an undefined cell index.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/raycast.hpp>
#include <strata/mapping/raycast_grid.hpp>
#include <string>

#include "mapping/scenes.hpp"
#include "test_support.hpp"

namespace strata::mapping {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using strata::test::expect_one_line_with;
using strata::test::invalid_argument_message;

TEST(MapRange, TheRangeIsHalfTheCellIndexRange) {
  const MlsMap map;  // 0.1 m cells
  EXPECT_NEAR(max_coordinate(map), 0.1 * 1073741824.0, 1e-3);
  EXPECT_TRUE(in_range(map, 1e8, -1e8));
  EXPECT_FALSE(in_range(map, 2e8, 0.0));
  EXPECT_FALSE(in_range(map, 0.0, kNaN));
  EXPECT_FALSE(in_range(map, std::numeric_limits<double>::infinity(), 0.0));
  EXPECT_EQ(range_problem(map, {1.0, 2.0, 3.0}, "p"), "");
  EXPECT_EQ(range_problem(map, {kNaN, 2.0, 3.0}, "the start"),
            "the start (nan, 2.00, 3.00) is not finite");
  EXPECT_EQ(range_problem(map, {1.0, 2.0, kNaN}, "p"), "p (1.00, 2.00, nan) is not finite");
  expect_one_line_with(range_problem(map, {5e9, 0.0, 0.0}, "p"),
                       "lies beyond the map's range of +-1.07e+08 m");
}

TEST(MapRange, InsertionBeyondTheMapsRangeIsAnErrorAndLeavesTheMapUnchanged) {
  MlsMap map;
  insert_scan(map, test::scan_from_world({{1, 0, 0}}));
  const MlsMap before = map;
  InsertParams p;
  p.max_abs_coordinate = 1e12;  // wider than the map can hold: the map's range still applies
  const std::string m = invalid_argument_message([&] {
    insert_scan(map, test::scan_from_world({{1, 0, 0}, {5e8f, 0, 0}}), p);
  });
  expect_one_line_with(m, "(the map's range)");
  EXPECT_TRUE(map == before);
  // The default limit, 1e6 m, comes first.
  expect_one_line_with(invalid_argument_message([&] {
                         insert_scan(map, test::scan_from_world({{0, 2e6f, 0}}));
                       }),
                       "lies beyond 1000000");
  EXPECT_TRUE(map == before);
}

TEST(MapRange, InsertionWithANaNPoseIsAnError) {
  MlsMap map;
  data::Scan s = test::scan_from_world({{1, 0, 0}});
  s.T_world_sensor.linear()(0, 0) = kNaN;
  expect_one_line_with(invalid_argument_message([&] { insert_scan(map, s); }),
                       "sensor pose is not finite");
  EXPECT_EQ(map.patch_count(), 0u);
}

TEST(MapRange, RaysFromOrToBeyondTheMapsRangeAreErrors) {
  MlsMap map;
  insert_scan(map, test::scan_from_world(test::flat(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f)));
  const RaycastParams p;
  expect_one_line_with(invalid_argument_message([&] {
                         raycast(map, {5e8, 0, 1}, {0, 0, -1}, p);
                       }),
                       "raycast: the origin (5e+08, 0, 1) lies beyond the map's range");
  RaycastParams far = p;
  far.max_range = 1e9;  // from inside the range, out of it
  expect_one_line_with(invalid_argument_message([&] {
                         raycast(map, {0, 0, 1}, {1, 0, 0}, far);
                       }),
                       "the ray's end");
  const RaycastGrid grid(map, p);
  expect_one_line_with(invalid_argument_message([&] {
                         grid.cast({-5e8, 0, 1}, {1, 0, 0});
                       }),
                       "RaycastGrid::cast: the origin");
  expect_one_line_with(invalid_argument_message([&] {
                         grid.cast({0, 0, 1}, {0, 1, 0}, 1e9);
                       }),
                       "the ray's end");
  // Inside the range all is as before.
  EXPECT_TRUE(raycast(map, {0.05, 0.05, 1}, {0, 0, -1}, p).hit);
  EXPECT_TRUE(grid.cast({0.05, 0.05, 1}, {0, 0, -1}).hit);
}

}  // namespace
}  // namespace strata::mapping
