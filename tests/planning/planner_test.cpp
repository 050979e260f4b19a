// OMPL on the analytic terrains: valid paths within 10 % of the Dijkstra optimum, and a status
// on every result.

#include <gtest/gtest.h>

#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/traversability.hpp>

#include "planning/analytic_maps.hpp"

namespace strata::planning {
namespace {

using namespace test;

std::vector<mapping::Patch> floor0(int, int) { return {surface_patch(0.0f)}; }

PlannerParams quick(PlannerType type = PlannerType::lazyprmstar) {
  PlannerParams p;
  p.type = type;
  p.time_limit = type == PlannerType::rrtstar ? 0.5 : 2.0;  // RRT* refines for all of it
  return p;
}

TEST(Planner, FlatFloorWithEachPlanner) {
  const Scene s(terrain(0, 40, 0, 40, floor0));
  for (PlannerType type : {PlannerType::lazyprmstar, PlannerType::prmstar, PlannerType::rrtstar}) {
    MlsPlanner planner(s.map, s.layer, quick(type));
    const PlanResult r = planner.plan(at(5, 5), at(34, 30));
    SCOPED_TRACE(to_string(type));
    EXPECT_NEAR(s.dijkstra_cost(at(5, 5), at(34, 30)), octile(29, 25), 1e-5);
    expect_valid_and_near_optimal(s, planner, r, at(5, 5), at(34, 30));
  }
}

TEST(Planner, RampWithinTheLimit) {
  const Scene s(terrain(0, 80, 0, 30, [](int x, int) {
    const float z = x < 20 ? 0.0f : mapping::test::ramp_height(std::min(x, 60), 20, 10.0);
    return std::vector<mapping::Patch>{surface_patch(z)};
  }));
  MlsPlanner planner(s.map, s.layer, quick());
  const double top = mapping::test::ramp_height(60, 20, 10.0);
  expect_valid_and_near_optimal(s, planner, planner.plan(at(5, 15), at(75, 15, top)), at(5, 15),
                                at(75, 15, top));
}

TEST(Planner, UnreachableGoalIsNoPathNeverApproximate) {
  const Scene s(terrain(0, 80, 0, 30, [](int x, int) {
    const float z = x < 20 ? 0.0f : mapping::test::ramp_height(std::min(x, 40), 20, 30.0);
    return std::vector<mapping::Patch>{surface_patch(z)};
  }));
  MlsPlanner planner(s.map, s.layer, quick());
  const double top = mapping::test::ramp_height(40, 20, 30.0);
  const PlanResult r = planner.plan(at(5, 15), at(60, 15, top));
  EXPECT_EQ(r.status, PlanStatus::no_path) << r.message;
  EXPECT_TRUE(r.waypoints.empty());
  // On the steep ramp itself the goal is not traversable.
  EXPECT_EQ(planner.plan(at(5, 15), at(30, 15, mapping::test::ramp_height(30, 20, 30.0))).status,
            PlanStatus::invalid_goal);
}

TEST(Planner, BadStartsAndGoalsGiveTheirStatusAndOneLine) {
  // A wall across x = 20 with a gap; the map ends at x = 40.
  const Scene s(terrain(0, 40, 0, 40, [](int x, int y) {
    if (x == 20 && y < 30) return std::vector<mapping::Patch>{wall_patch(0.0f, 2.0f)};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  }));
  MlsPlanner planner(s.map, s.layer, quick());
  auto expect = [&](const PlanResult& r, PlanStatus status) {
    EXPECT_EQ(r.status, status) << to_string(r.status) << ": " << r.message;
    EXPECT_TRUE(r.waypoints.empty());
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.message.find('\n'), std::string::npos);
  };
  expect(planner.plan(at(100, 20), at(10, 10)), PlanStatus::invalid_start);  // off the map
  expect(planner.plan(at(10, 10), at(100, 20)), PlanStatus::invalid_goal);
  expect(planner.plan(at(10, 10), at(10, 10, 5.0)), PlanStatus::invalid_goal);  // no level there
  expect(planner.plan(at(0, 20), at(10, 10)), PlanStatus::invalid_start);       // the map's edge
  expect(planner.plan(at(10, 10), at(39, 39)), PlanStatus::invalid_goal);
  expect(planner.plan(at(20, 10, 2.0), at(10, 10)), PlanStatus::invalid_start);  // on the wall
  expect(planner.plan(at(10, 10), at(20, 10, 1.0)), PlanStatus::invalid_goal);   // inside it
  expect(planner.plan(at(21, 10), at(10, 10)), PlanStatus::invalid_start);       // next to it
  const PlanResult ok = planner.plan(at(10, 10), at(30, 10));
  expect_valid_and_near_optimal(s, planner, ok, at(10, 10), at(30, 10));
}

TEST(Planner, AMapWithoutTraversablePatchesIsNoPathAtOnce) {
  // Rough ground everywhere: nothing is traversable, and the answer must not wait for the time
  // limit.
  const Scene s(terrain(0, 40, 0, 40, [](int x, int y) {
    return std::vector<mapping::Patch>{surface_patch((x + y) % 2 == 0 ? 0.2f : 0.0f)};
  }));
  PlannerParams p = quick();
  p.time_limit = 30.0;
  MlsPlanner planner(s.map, s.layer, p);
  EXPECT_EQ(planner.graph().traversable_nodes, 0u);
  const PlanResult r = planner.plan(at(10, 10), at(30, 30));
  EXPECT_EQ(r.status, PlanStatus::no_path) << r.message;
  EXPECT_LT(r.seconds, 1.0);
  const mapping::MlsMap empty;
  const mapping::TraversabilityMap none = mapping::compute_traversability(empty);
  MlsPlanner nothing(empty, none, p);
  EXPECT_EQ(nothing.plan(at(1, 1), at(2, 2)).status, PlanStatus::no_path);
}

TEST(Planner, AroundAnAbysmAndAPlatform) {
  const Scene s(terrain(0, 60, 0, 40, [](int x, int y) {
    if (x >= 25 && x < 35 && y >= 15 && y < 25) return std::vector<mapping::Patch>{};  // pit
    const bool up = x >= 40 && x < 45 && y >= 5 && y < 30;
    return std::vector<mapping::Patch>{surface_patch(up ? 0.3f : 0.0f)};
  }));
  MlsPlanner planner(s.map, s.layer, quick());
  expect_valid_and_near_optimal(s, planner, planner.plan(at(10, 20), at(55, 20)), at(10, 20),
                                at(55, 20));
}

// A wall across the map (x = 30) with a door of `door` cells centred on y = 20.
Scene door_scene(int door) {
  const int lo = 20 - door / 2;
  return Scene(terrain(0, 60, 0, 40, [=](int x, int y) {
    if (x == 30 && (y < lo || y >= lo + door))
      return std::vector<mapping::Patch>{wall_patch(0.0f, 2.0f)};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  }));
}

TEST(Planner, DoorExactlyOneRobotWidePasses) {
  const Scene s = door_scene(5);  // 0.50 m; the Pioneer 2-AT is 0.49 m wide
  EXPECT_GT(s.t(30, 20), 0.0f);
  EXPECT_NEAR(s.dijkstra_cost(at(10, 20), at(50, 20)), octile(40, 0), 1e-5);
  PlannerParams p = quick();
  p.time_limit = 5.0;
  MlsPlanner planner(s.map, s.layer, p);
  expect_valid_and_near_optimal(s, planner, planner.plan(at(10, 20), at(50, 20)), at(10, 20),
                                at(50, 20));
}

TEST(Planner, DoorSlightlyTooNarrowIsNoPath) {
  const Scene s = door_scene(4);  // 0.40 m
  for (int y = 15; y < 25; ++y) EXPECT_FLOAT_EQ(s.t(30, y), 0.0f);
  MlsPlanner planner(s.map, s.layer, quick());
  EXPECT_EQ(planner.plan(at(10, 20), at(50, 20)).status, PlanStatus::no_path);
}

TEST(Planner, ABudgetOfChecksGivesTheSameAnswerOnEveryRun) {
  // A door 0.1 m wider than the robot between ends off its axis: the query grows the roadmap while
  // it searches, so a budget of time would end it wherever the machine got to.
  const Scene s = door_scene(6);
  PlannerParams p = quick();
  p.roadmap_min_vertices = 10;
  p.roadmap_density = 0.1;
  p.time_limit = 60.0;
  p.max_checks = 2000;
  std::vector<PlanResult> runs;
  for (int i = 0; i < 2; ++i) {
    MlsPlanner planner(s.map, s.layer, p);
    runs.push_back(planner.plan(at(10, 5), at(50, 35)));
  }
  EXPECT_EQ(runs[0].status, PlanStatus::exact) << runs[0].message;
  EXPECT_EQ(runs[1].status, PlanStatus::exact) << runs[1].message;
  EXPECT_EQ(runs[0].waypoints, runs[1].waypoints);
  EXPECT_EQ(runs[0].message, runs[1].message);
  // One check is no search at all: the budget, not the time, ends it, and says so.
  p.max_checks = 1;
  MlsPlanner starved(s.map, s.layer, p);
  const PlanResult r = starved.plan(at(10, 5), at(50, 35));
  EXPECT_EQ(r.status, PlanStatus::timeout);
  EXPECT_NE(r.message.find("within 1 checks"), std::string::npos) << r.message;
  EXPECT_LT(r.seconds, 5.0);
}

TEST(Planner, TheClearanceIsKeptFreeBesideTheFootprint) {
  const Scene s = door_scene(6);  // 0.60 m: the footprint's 0.49 m plus 2 x 3 cm fit
  PlannerParams p = quick();
  p.time_limit = 5.0;
  p.footprint.clearance = 0.03;
  MlsPlanner planner(s.map, s.layer, p);
  expect_valid_and_near_optimal(s, planner, planner.plan(at(10, 20), at(50, 20)), at(10, 20),
                                at(50, 20));
  p.footprint.clearance = 0.06;  // 0.61 m
  p.time_limit = 0.5;
  MlsPlanner tight(s.map, s.layer, p);
  EXPECT_NE(tight.plan(at(10, 20), at(50, 20)).status, PlanStatus::exact);
  // Standing in the door on its axis, across it: 0.275 m to either side fits 0.30 m, 0.305 m
  // does not.
  const Eigen::Vector3d in_door(3.05, 2.0, 0.0);
  EXPECT_TRUE(planner.can_stand(in_door, 0.0, false));
  EXPECT_FALSE(tight.can_stand(in_door, 0.0, false));
  p.footprint.clearance = -0.01;
  EXPECT_NE(validate(p).find("footprint.clearance"), std::string::npos);
}

// Nearest approach of a path's segments (sampled every centimetre) to the box [x0, x1] x [y0, y1].
double nearest_approach(const std::vector<Eigen::Vector3d>& path, double x0, double x1, double y0,
                        double y1) {
  double best = INFINITY;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1].head<2>(), b = path[i].head<2>();
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.01));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k) / n);
      const double dx = std::max({x0 - q.x(), 0.0, q.x() - x1}),
                   dy = std::max({y0 - q.y(), 0.0, q.y() - y1});
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

TEST(Planner, SimplifiedPathsKeepTheMarginOffTheJambs) {
  // From north-west of a 1.2 m door to north-east of it: the cheapest way hugs the door's north
  // jamb (the wall from y = 2.6 m). Simplified with a 10 cm margin, the path passes it farther
  // off than simplified without; both are valid plans.
  const Scene s = door_scene(12);
  PlannerParams p = quick();
  p.time_limit = 5.0;
  MlsPlanner shaving(s.map, s.layer, p);
  const PlanResult without = shaving.plan(at(10, 30), at(50, 30));
  p.simplify_margin = 0.1;
  MlsPlanner kept(s.map, s.layer, p);
  const PlanResult with_margin = kept.plan(at(10, 30), at(50, 30));
  ASSERT_EQ(without.status, PlanStatus::exact) << without.message;
  ASSERT_EQ(with_margin.status, PlanStatus::exact) << with_margin.message;
  EXPECT_TRUE(shaving.check_path(with_margin.waypoints).valid);
  const double jamb_without = nearest_approach(without.waypoints, 3.0, 3.1, 2.6, 4.0);
  const double jamb_with = nearest_approach(with_margin.waypoints, 3.0, 3.1, 2.6, 4.0);
  EXPECT_GT(jamb_with, jamb_without + 0.05);
  EXPECT_GE(with_margin.length, without.length);
  p.simplify_margin = -0.1;
  EXPECT_NE(validate(p).find("simplify_margin"), std::string::npos);
}

// Road at z = 0 everywhere; a bridge along x over y in [10, 20): a 10 degree ramp up from x = 14
// (it reaches the deck's height just before x = 60), a deck at kDeck over x in [60, 90) with the
// road passing beneath it, and a ramp down to x = 136.
constexpr float kDeck = 0.8f;
float bridge_height(int x) {
  if (x < 14 || x >= 136) return 0.0f;
  if (x < 60) return std::min(kDeck, mapping::test::ramp_height(x, 14, 10.0));
  if (x < 90) return kDeck;
  return std::min(kDeck, mapping::test::ramp_height(136 - x, 0, 10.0));
}
Scene bridge_scene() {
  return Scene(terrain(0, 150, 0, 30, [](int x, int y) {
    if (y < 10 || y >= 20 || x < 14 || x >= 136)
      return std::vector<mapping::Patch>{surface_patch(0.0f)};
    if (x >= 60 && x < 90)
      return std::vector<mapping::Patch>{surface_patch(0.0f), surface_patch(kDeck)};
    return std::vector<mapping::Patch>{surface_patch(bridge_height(x))};
  }));
}

TEST(Planner, FromUnderTheBridgeToItsDeckGoesByTheRamp) {
  const Scene s = bridge_scene();
  EXPECT_GT(s.t(75, 15, 0), 0.0f);  // the passage under the deck has room
  EXPECT_GT(s.t(75, 15, 1), 0.0f);  // the deck
  const Eigen::Vector3d under = at(75, 15, 0.0), deck = at(75, 15, kDeck);
  const double cost = s.dijkstra_cost(under, deck);
  ASSERT_TRUE(std::isfinite(cost));
  EXPECT_GT(cost, 2 * (75 - 45) * kRes);  // out from under the deck and back up the ramp
  PlannerParams p = quick();
  p.time_limit = 5.0;
  MlsPlanner planner(s.map, s.layer, p);
  const PlanResult r = planner.plan(under, deck);
  expect_valid_and_near_optimal(s, planner, r, under, deck);
  bool on_ramp = false;
  for (const auto& w : r.waypoints) on_ramp |= w.z() > 0.05 && w.z() < kDeck - 0.05;
  // Waypoints may sit only at the ramp's ends; then the walk between them climbs it.
  if (!on_ramp) {
    for (std::size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
      on_ramp |= std::abs(r.waypoints[i].z() - r.waypoints[i + 1].z()) > 0.3;
    }
  }
  EXPECT_TRUE(on_ramp);
}

TEST(Planner, TwoLevelsThroughTheRampAndUnderTheDeck) {
  const Scene s = bridge_scene();
  MlsPlanner planner(s.map, s.layer, quick());
  // Along the road beneath the deck, across the bridge's line, without climbing it.
  const PlanResult under = planner.plan(at(75, 2), at(75, 27));
  expect_valid_and_near_optimal(s, planner, under, at(75, 2), at(75, 27));
  for (const auto& w : under.waypoints) EXPECT_LT(w.z(), 0.05);
  // From the road near one end onto the deck (the roadmap of the first query is reused).
  expect_valid_and_near_optimal(s, planner, planner.plan(at(5, 15), at(80, 15, kDeck)), at(5, 15),
                                at(80, 15, kDeck));
}

TEST(Planner, RoadmapSurvivesAMapChangeAndThePathIsReplannedWhenItBecameInvalid) {
  mapping::MlsMap map = terrain(0, 60, 0, 40, floor0);
  mapping::TraversabilityMap layer = mapping::compute_traversability(map);
  MlsPlanner planner(map, layer, quick());
  planner.build_roadmap(0.2);
  const std::size_t vertices = planner.roadmap_vertices();
  EXPECT_GT(vertices, 300u);
  const PlanResult first = planner.plan(at(5, 20), at(55, 20));
  ASSERT_EQ(first.status, PlanStatus::exact) << first.message;
  // A change far from the path leaves it valid: no replan.
  std::vector<mapping::CellEdit> far{{{50, 2}, {surface_patch(0.0f), surface_patch(1.0f)}}};
  mapping::MapDelta d = mapping::apply_edits(map, far);
  mapping::update_traversability(layer, map, d);
  planner.update(map, d);
  const Revalidation kept = planner.revalidate(first.waypoints);
  EXPECT_TRUE(kept.check.valid) << kept.check.reason;
  EXPECT_FALSE(kept.replanned);
  // A wall appears across the straight line, leaving a gap at the top.
  std::vector<mapping::CellEdit> wall;
  for (int y = 0; y < 32; ++y) wall.push_back({{30, y}, {wall_patch(0.0f, 1.0f)}});
  d = mapping::apply_edits(map, wall);
  mapping::update_traversability(layer, map, d);
  planner.update(map, d);
  EXPECT_EQ(planner.revision(), map.revision());
  EXPECT_FALSE(planner.check_path(first.waypoints).valid);
  EXPECT_GE(planner.roadmap_vertices(), vertices / 2);  // kept, not rebuilt
  const Revalidation again = planner.revalidate(first.waypoints);
  EXPECT_FALSE(again.check.valid);
  EXPECT_TRUE(again.replanned);
  const Scene truth(map);
  expect_valid_and_near_optimal(truth, planner, again.plan, at(5, 20), at(55, 20));
  EXPECT_GT(again.plan.cost, first.cost + 0.5);  // the detour to the gap
}

}  // namespace
}  // namespace strata::planning
