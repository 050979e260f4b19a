// The planner's limits: positions that are not finite or lie beyond the map's range are caller
// errors (std::invalid_argument, one line); an empty path too; start == goal and paths of
// one waypoint have a defined answer.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <strata/mapping/traversability.hpp>
#include <string>

#include "planning/analytic_maps.hpp"
#include "test_support.hpp"

namespace strata::planning {
namespace {

using namespace test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A 4 x 4 m floor with a wall across x = 20 (cells).
Scene floor_with_wall() {
  return Scene(terrain(0, 40, 0, 40, [](int x, int y) {
    if (x == 20 && y < 30) return std::vector<mapping::Patch>{wall_patch(0.0f, 2.0f)};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  }));
}

using strata::test::expect_one_line_with;
using strata::test::invalid_argument_message;

TEST(PlannerLimits, NaNStartGoalOrHeadingIsAnError) {
  const Scene s = floor_with_wall();
  MlsPlanner planner(s.map, s.layer);
  expect_one_line_with(invalid_argument_message([&] {
                         planner.plan({kNaN, 1.0, 0.0}, at(10, 10));
                       }),
                       "MlsPlanner::plan: the start (nan, 1.00, 0.00) is not finite");
  expect_one_line_with(invalid_argument_message([&] {
                         planner.plan(at(10, 10), {1.0, 1.0, kNaN});
                       }),
                       "the goal (1.00, 1.00, nan) is not finite");
  expect_one_line_with(
      invalid_argument_message([&] { planner.plan(at(10, 10), at(30, 10), kNaN); }),
      "start_yaw is not finite");
  expect_one_line_with(invalid_argument_message([&] {
                         planner.travel_costs({kNaN, 0.0, 0.0});
                       }),
                       "is not finite");
  EXPECT_FALSE(planner.patch_at({kNaN, 1.0, 0.0}));
  EXPECT_FALSE(planner.patch_at({1.0, 1.0, kNaN}));
  EXPECT_FALSE(planner.can_stand({kNaN, 1.0, 0.0}));
  // The planner still works afterwards.
  EXPECT_EQ(planner.plan(at(10, 10), at(30, 10)).status, PlanStatus::exact);
}

TEST(PlannerLimits, PositionsBeyondTheMapsRangeAreErrors) {
  const Scene s = floor_with_wall();
  MlsPlanner planner(s.map, s.layer);
  expect_one_line_with(invalid_argument_message([&] {
                         planner.plan({1e12, 1.0, 0.0}, at(10, 10));
                       }),
                       "the start (1e+12, 1, 0) lies beyond the map's range of +-1.07e+08 m");
  expect_one_line_with(invalid_argument_message([&] {
                         planner.plan(at(10, 10), {1.0, -3e9, 0.0});
                       }),
                       "the goal");
  EXPECT_FALSE(planner.patch_at({1e12, 1.0, 0.0}));
  // Far, but inside the range: on no patch, the status says so.
  EXPECT_EQ(planner.plan({1e7, 1.0, 0.0}, at(10, 10)).status, PlanStatus::invalid_start);
  expect_one_line_with(invalid_argument_message([&] { locate_patch(s.map, s.layer, 1e12, 0.0); }),
                       "locate_patch: the position (1e+12, 0, 0) lies beyond the map's range");
  expect_one_line_with(
      invalid_argument_message([&] { nearest_traversable(s.map, s.layer, kNaN, 0.0); }),
      "is not finite");
  expect_one_line_with(
      invalid_argument_message([&] { nearest_traversable(s.map, s.layer, 1.0, 0.0, 1e9); }),
      "max_radius");
}

TEST(PlannerLimits, StartEqualToGoalIsAPathOfLengthZero) {
  const Scene s = floor_with_wall();
  MlsPlanner planner(s.map, s.layer);
  const PlanResult r = planner.plan(at(10, 10), at(10, 10));
  EXPECT_EQ(r.status, PlanStatus::exact) << r.message;
  ASSERT_EQ(r.waypoints.size(), 2u);
  EXPECT_EQ(r.waypoints[0], r.waypoints[1]);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.length, 0.0);
  // Its re-validation keeps it; on the wall it is an invalid start as any other.
  const Revalidation v = planner.revalidate(r.waypoints);
  EXPECT_TRUE(v.check.valid) << v.check.reason;
  EXPECT_FALSE(v.replanned);
  EXPECT_EQ(planner.plan(at(20, 10, 2.0), at(20, 10, 2.0)).status, PlanStatus::invalid_start);
}

TEST(PlannerLimits, PathsWithoutSegments) {
  const Scene s = floor_with_wall();
  MlsPlanner planner(s.map, s.layer);
  expect_one_line_with(invalid_argument_message([&] { planner.check_path({}); }),
                       "MlsPlanner::check_path: the path has no waypoints");
  expect_one_line_with(invalid_argument_message([&] { planner.revalidate({}); }),
                       "the path has no waypoints");
  expect_one_line_with(invalid_argument_message([&] {
                         planner.check_path({at(10, 10), {kNaN, 0.0, 0.0}});
                       }),
                       "waypoint 1 (nan, 0.00, 0.00) is not finite");
  expect_one_line_with(invalid_argument_message([&] { planner.check_path({at(10, 10)}, kNaN); }),
                       "start_yaw is not finite");
  // One waypoint: valid where the robot can stand, not on the wall or off the map.
  EXPECT_TRUE(planner.check_path({at(10, 10)}).valid);
  EXPECT_FALSE(planner.check_path({at(20, 10, 2.0)}).valid);
  EXPECT_FALSE(planner.check_path({at(100, 10)}).valid);
  const Revalidation r = planner.revalidate({at(10, 10)});
  EXPECT_TRUE(r.check.valid);
  EXPECT_EQ(r.plan.status, PlanStatus::exact);
  EXPECT_EQ(r.plan.waypoints.size(), 1u);
  EXPECT_EQ(r.plan.length, 0.0);
}

}  // namespace
}  // namespace strata::planning
