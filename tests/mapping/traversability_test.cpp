#include <gtest/gtest.h>

#include <cmath>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/traversability.hpp>

#include "mapping/terrain.hpp"
#include "test_support.hpp"

namespace strata::mapping {
namespace {

using test::surface_patch;
using test::terrain;

float t_at(const TraversabilityMap& layer, int x, int y, int i = 0) {
  return *layer.value({{x, y}, i});
}
float base_at(const TraversabilityMap& layer, int x, int y, int i = 0) {
  return *layer.base({{x, y}, i});
}

TEST(Traversability, PropagationPassesFollowFromTheRobotRadius) {
  TraversabilityParams p;  // Pioneer 2-AT: half width 0.245 m
  EXPECT_EQ(propagation_iterations(p, 0.1), 1);
  p.robot_radius = 0.30;
  EXPECT_EQ(propagation_iterations(p, 0.1), 2);
  p.robot_radius = 0.05;
  EXPECT_EQ(propagation_iterations(p, 0.1), 0);
  p.iterations = 4;
  EXPECT_EQ(propagation_iterations(p, 0.1), 4);
}

TEST(Traversability, FlatFloorIsFullyTraversableInsideAndZeroAtItsEdge) {
  const MlsMap map =
      terrain(0, 20, 0, 20, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  const TraversabilityMap t = compute_traversability(map);
  EXPECT_FLOAT_EQ(t_at(t, 10, 10), 1.0f);
  EXPECT_FLOAT_EQ(base_at(t, 0, 5), 0.0f);  // 5 neighbours only
  EXPECT_FLOAT_EQ(t_at(t, 1, 5), 0.0f);     // grown by one pass (K = 1)
  EXPECT_FLOAT_EQ(t_at(t, 2, 5), 1.0f);
}

TEST(Traversability, RampOfTenDegreesGivesOneMinusTenOverMaxSlope) {
  const MlsMap map = terrain(0, 30, 0, 10, [](int x, int) {
    return std::vector<Patch>{surface_patch(test::ramp_height(x, 0, 10.0))};
  });
  const TraversabilityParams p;
  const TraversabilityMap t = compute_traversability(map, p);
  const double expected = 1.0 - (10.0 * M_PI / 180.0) / p.max_slope;  // 0.6, roughness 0
  EXPECT_NEAR(base_at(t, 15, 5), expected, 1e-5);
  EXPECT_NEAR(t_at(t, 15, 5), expected, 1e-5);  // a uniform field stays uniform
}

TEST(Traversability, RampBeyondTheLimitIsNotTraversable) {
  const MlsMap map = terrain(0, 30, 0, 10, [](int x, int) {
    return std::vector<Patch>{surface_patch(test::ramp_height(x, 0, 30.0))};
  });
  const TraversabilityMap t = compute_traversability(map);
  EXPECT_FLOAT_EQ(base_at(t, 15, 5), 0.0f);
}

TEST(Traversability, StepAboveTheLimitIsAnObstacleOnBothSides) {
  const MlsMap map = terrain(0, 30, 0, 10, [](int x, int) {
    return std::vector<Patch>{surface_patch(x < 15 ? 0.0f : 0.2f)};
  });
  const TraversabilityMap t = compute_traversability(map);
  EXPECT_FLOAT_EQ(base_at(t, 14, 5), 0.0f);  // looks up the step
  EXPECT_FLOAT_EQ(base_at(t, 15, 5), 0.0f);  // looks down it
  EXPECT_FLOAT_EQ(base_at(t, 12, 5), 1.0f);
  const MlsMap low = terrain(0, 30, 0, 10, [](int x, int) {
    return std::vector<Patch>{surface_patch(x < 15 ? 0.0f : 0.05f)};
  });
  EXPECT_GT(base_at(compute_traversability(low), 14, 5), 0.0f);  // 5 cm: within the limit
}

TEST(Traversability, CheckerboardRoughnessMatchesHandComputation) {
  // z = +-h alternating: the plane fit is z = h/9; the mean squared residual is 720/729 h^2.
  const float h = 0.03f;
  const MlsMap map = terrain(0, 10, 0, 10, [&](int x, int y) {
    return std::vector<Patch>{surface_patch((x + y) % 2 == 0 ? h : -h)};
  });
  const TraversabilityParams p;
  const double roughness = 720.0 / 729.0 * h * h;
  EXPECT_NEAR(base_at(compute_traversability(map, p), 4, 4), 1.0 - roughness / p.max_roughness,
              1e-4);
}

TEST(Traversability, VerticalPatchesAndLowCeilingsAreNotTraversable) {
  const MlsMap map = terrain(0, 10, 0, 10, [](int x, int) {
    if (x == 5) return std::vector<Patch>{surface_patch(0.0f), surface_patch(0.5f)};  // low shelf
    if (x == 7) return std::vector<Patch>{surface_patch(0.0f), surface_patch(0.8f)};  // table
    return std::vector<Patch>{surface_patch(0.0f)};
  });
  const TraversabilityMap t = compute_traversability(map);
  EXPECT_FLOAT_EQ(base_at(t, 5, 5, 0), 0.0f);  // 0.5 m of free space < 0.6 m robot height
  EXPECT_GT(base_at(t, 7, 5, 0), 0.0f);        // under the table there is room
}

TEST(Traversability, ALowCeilingKeepsTheRobotARadiusAwayAsAWallDoes) {
  // A ramp's underside over the road in x = 15..19 (0.5 m of free space, less than the robot's
  // 0.6 m), and a wall from x = 35 on: the robot's centre keeps as far from both, the cells
  // whose centres lie closer than its radius (0.245 m) being zero.
  const MlsMap map = terrain(0, 50, 0, 10, [](int x, int) {
    if (x >= 35) return std::vector<Patch>{test::wall_patch(0.0f, 2.0f)};
    if (x >= 15 && x < 20) return std::vector<Patch>{surface_patch(0.0f), surface_patch(0.5f)};
    return std::vector<Patch>{surface_patch(0.0f)};
  });
  const TraversabilityMap t = compute_traversability(map);
  for (int y = 3; y < 7; ++y) {
    EXPECT_FLOAT_EQ(t_at(t, 15, y), 0.0f);
    EXPECT_FLOAT_EQ(t_at(t, 14, y), 0.0f);  // 0.1 m from the underside's edge
    EXPECT_FLOAT_EQ(t_at(t, 13, y), 0.0f);  // 0.2 m: the body would reach under it
    EXPECT_GT(t_at(t, 12, y), 0.5f);        // 0.3 m
    EXPECT_FLOAT_EQ(t_at(t, 20, y), 0.0f);  // and on its other side
    EXPECT_FLOAT_EQ(t_at(t, 21, y), 0.0f);
    EXPECT_GT(t_at(t, 22, y), 0.5f);
    EXPECT_FLOAT_EQ(t_at(t, 34, y), 0.0f);  // the same distances from the wall
    EXPECT_FLOAT_EQ(t_at(t, 33, y), 0.0f);
    EXPECT_GT(t_at(t, 32, y), 0.5f);
  }
}

// DESIGN.md 3: a patch is judged by its top, vertical or not. Walls, poles and step faces fail
// because their neighbours lie far below the top on at least one side.
TEST(Traversability, WallsPolesAndStepFacesStayNonTraversable) {
  // A thin wall 2 m high along y at x = 10.
  const MlsMap thin = terrain(0, 20, 0, 20, [](int x, int) {
    return std::vector<Patch>{x == 10 ? test::wall_patch(0.0f, 2.0f) : surface_patch(0.0f)};
  });
  const TraversabilityMap tt = compute_traversability(thin);
  for (int y = 2; y < 18; ++y) EXPECT_FLOAT_EQ(base_at(tt, 10, y), 0.0f) << y;
  // A wall 4 cells thick seen only from its sides: its two faces are vertical patches topped at
  // the highest point seen (1.2 m), its inside is unknown.
  const MlsMap thick = terrain(0, 20, 0, 20, [](int x, int) {
    if (x == 8 || x == 11) return std::vector<Patch>{test::wall_patch(0.0f, 1.2f)};
    if (x == 9 || x == 10) return std::vector<Patch>{};
    return std::vector<Patch>{surface_patch(0.0f)};
  });
  const TraversabilityMap tk = compute_traversability(thick);
  for (int y = 2; y < 18; ++y) {
    EXPECT_FLOAT_EQ(base_at(tk, 8, y), 0.0f) << y;
    EXPECT_FLOAT_EQ(base_at(tk, 11, y), 0.0f) << y;
  }
  // The same wall two cells thick, faces adjacent: each face is level with the other and along
  // the wall, but the floor on its outer side lies 1.2 m below.
  const MlsMap pair = terrain(0, 20, 0, 20, [](int x, int) {
    if (x == 9 || x == 10) return std::vector<Patch>{test::wall_patch(0.0f, 1.2f)};
    return std::vector<Patch>{surface_patch(0.0f)};
  });
  const TraversabilityMap tp = compute_traversability(pair);
  for (int y = 2; y < 18; ++y) EXPECT_FLOAT_EQ(base_at(tp, 9, y), 0.0f) << y;
  // A pole: one cell, 1.5 m.
  const MlsMap pole = terrain(0, 20, 0, 20, [](int x, int y) {
    return std::vector<Patch>{x == 10 && y == 10 ? test::wall_patch(0.0f, 1.5f)
                                                 : surface_patch(0.0f)};
  });
  EXPECT_FLOAT_EQ(base_at(compute_traversability(pole), 10, 10), 0.0f);
  // A 0.15 m step: the face cell is vertical with its top level with the upper floor, 0.15 m
  // above the lower one.
  const MlsMap step = terrain(0, 20, 0, 20, [](int x, int) {
    if (x == 10) return std::vector<Patch>{test::wall_patch(0.0f, 0.15f)};
    return std::vector<Patch>{surface_patch(x > 10 ? 0.15f : 0.0f)};
  });
  const TraversabilityMap ts = compute_traversability(step);
  for (int y = 2; y < 18; ++y) EXPECT_FLOAT_EQ(base_at(ts, 10, y), 0.0f) << y;
  EXPECT_FLOAT_EQ(base_at(ts, 13, 10), 1.0f);  // the upper floor itself is fine
}

TEST(Traversability, AVerticalPatchLevelWithAllItsNeighboursIsJudgedByItsTop) {
  // A deck at 0.8 m over x >= 10 whose edge rests on a wall: the edge cells (x = 10) are
  // vertical patches from the floor to the deck's top; a level platform continues at x < 10
  // (where a ramp would land), so the edge's top is level with all 8 neighbours.
  const MlsMap deck = terrain(0, 20, 0, 20, [](int x, int) {
    if (x == 10) return std::vector<Patch>{test::wall_patch(0.0f, 0.8f)};
    return std::vector<Patch>{surface_patch(0.8f)};
  });
  const TraversabilityMap t = compute_traversability(deck);
  for (int y = 2; y < 18; ++y) EXPECT_FLOAT_EQ(base_at(t, 10, y), 1.0f) << y;
  EXPECT_FLOAT_EQ(t_at(t, 10, 10), 1.0f);
  // The same edge with open ground 0.8 m below on one side is a wall top, not a landing.
  const MlsMap open = terrain(0, 20, 0, 20, [](int x, int) {
    if (x == 10) return std::vector<Patch>{test::wall_patch(0.0f, 0.8f)};
    return std::vector<Patch>{surface_patch(x > 10 ? 0.8f : 0.0f)};
  });
  EXPECT_FLOAT_EQ(base_at(compute_traversability(open), 10, 10), 0.0f);
  // A 0.15 m step whose face spilled into the cell below it (two vertical cells): the face cell
  // is level with the step top and the spill, but the spill stands next to the lower floor, so
  // the face stays an edge and the robot keeps its margin from it.
  const MlsMap spill = terrain(0, 20, 0, 20, [](int x, int) {
    if (x == 10 || x == 11) return std::vector<Patch>{test::wall_patch(0.0f, 0.15f)};
    return std::vector<Patch>{surface_patch(x < 10 ? 0.15f : 0.0f)};
  });
  const TraversabilityMap ts = compute_traversability(spill);
  EXPECT_FLOAT_EQ(base_at(ts, 10, 10), 0.0f);
  EXPECT_FLOAT_EQ(t_at(ts, 9, 10), 0.0f);  // grown from the face
  EXPECT_GT(t_at(ts, 8, 10), 0.0f);
  // A wall under a ceiling: the floor cell next to the wall holds the wall's face up to the
  // ceiling, level with the ceiling patches of the room; the wall's inside is unknown. The face
  // stays a wall and the ceiling's rim stays at zero.
  const MlsMap room = terrain(0, 20, 0, 20, [](int x, int) {
    if (x == 10 || x == 11) return std::vector<Patch>{test::wall_patch(0.0f, 2.5f)};
    if (x > 11) return std::vector<Patch>{};
    return std::vector<Patch>{surface_patch(0.0f), surface_patch(2.5f)};
  });
  const TraversabilityMap tr = compute_traversability(room);
  EXPECT_FLOAT_EQ(base_at(tr, 10, 10), 0.0f);
  EXPECT_FLOAT_EQ(t_at(tr, 9, 10, 1), 0.0f);
}

TEST(Traversability, PropagationKeepsTheAbysmEdgeAtZero) {
  // A pit with no lower patches seen yet: its rim has fewer than 8 neighbours.
  const MlsMap map = terrain(0, 30, 0, 30, [](int x, int y) {
    if (x >= 10 && x < 20 && y >= 10 && y < 20) return std::vector<Patch>{};
    return std::vector<Patch>{surface_patch(0.0f)};
  });
  TraversabilityParams p;
  p.iterations = 3;
  const TraversabilityMap t = compute_traversability(map, p);
  for (int y = 8; y < 22; ++y) {
    EXPECT_FLOAT_EQ(t_at(t, 9, y), 0.0f);  // rim
    EXPECT_FLOAT_EQ(t_at(t, 6, y), 0.0f);  // grown by three passes
  }
  // K Jacobi passes move the zeros K rings; beyond them the averages only saw ones.
  EXPECT_FLOAT_EQ(t_at(t, 5, 15), 1.0f);
}

TEST(Traversability, PropagationIsTheGaussianAverageOfTheBaseValues) {
  // The foot of a 10 degree ramp: base values vary, none is zero near x = 10.
  const MlsMap map = terrain(0, 30, 0, 10, [](int x, int) {
    return std::vector<Patch>{surface_patch(test::ramp_height(x, 10, 10.0))};
  });
  TraversabilityParams p;
  p.iterations = 1;
  const TraversabilityMap t = compute_traversability(map, p);
  const double we = std::exp(-0.5 / (p.kernel_sigma * p.kernel_sigma));
  const double wd = std::exp(-1.0 / (p.kernel_sigma * p.kernel_sigma));
  for (int x = 8; x <= 12; ++x) {
    double sum = base_at(t, x, 5), weight = 1.0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        if (dx == 0 && dy == 0) continue;
        const double w = (dx == 0 || dy == 0) ? we : wd;
        sum += w * base_at(t, x + dx, 5 + dy);
        weight += w;
      }
    }
    EXPECT_NEAR(t_at(t, x, 5), sum / weight, 1e-6) << "x " << x;
  }
  EXPECT_LT(base_at(t, 11, 5), base_at(t, 9, 5));  // the field does vary there
}

TEST(Traversability, IncrementalUpdateEqualsFullRecomputation) {
  const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
  const data::AnalyticScene room = data::demo_room_scene();
  MlsMap map;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(-2.0, 0.5, 0.6);
  insert_scan(map, data::simulate_scan(room, pose, dirs, 30.0, 0.01, 1));
  TraversabilityMap layer = compute_traversability(map);
  for (int k = 0; k < 3; ++k) {
    pose.translation() = Eigen::Vector3d(-1.0 + 1.5 * k, -1.0 + 0.7 * k, 0.6);
    const InsertStats st =
        insert_scan(map, data::simulate_scan(room, pose, dirs, 30.0, 0.01, 2 + k));
    update_traversability(layer, map, st.delta.cells);
    EXPECT_TRUE(layer == compute_traversability(map)) << "after scan " << k;
  }
  EXPECT_GT(layer.size(), 10000u);
}

TEST(Traversability, IncrementalUpdateOfASmallChangeInALargeMap) {
  // 6 x 6 tiles; the change touches a few cells of one tile, so most tiles are not indexed.
  MlsMap map = terrain(0, 192, 0, 192, [](int x, int y) {
    return std::vector<Patch>{surface_patch(0.02f * std::sin(0.1f * x) * std::cos(0.13f * y))};
  });
  TraversabilityMap layer = compute_traversability(map);
  std::vector<CellIndex> touched;
  for (int x = 95; x < 99; ++x) {
    for (int y = 62; y < 66; ++y) {
      const Patch box = test::wall_patch(0.0f, 0.4f);
      map.set_patches({x, y}, &box, 1);
      touched.push_back({x, y});
    }
  }
  update_traversability(layer, map, touched);
  EXPECT_TRUE(layer == compute_traversability(map));
  EXPECT_FLOAT_EQ(t_at(layer, 93, 64), 0.0f);  // next to the new box, grown
  EXPECT_GT(t_at(layer, 90, 64), 0.0f);
}

TEST(Traversability, PngOfTheLayerIsWritten) {
  const MlsMap map =
      terrain(0, 12, 0, 7, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  const std::string path = (strata::test::temp_dir("trav") / "t.png").string();
  export_traversability_png(map, compute_traversability(map), path);
  EXPECT_TRUE(std::filesystem::exists(path));
  TraversabilityParams bad;
  bad.max_slope = -1;
  EXPECT_THROW(compute_traversability(map, bad), std::invalid_argument);
}

}  // namespace
}  // namespace strata::mapping
