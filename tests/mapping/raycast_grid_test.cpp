#include <gtest/gtest.h>

#include <random>
#include <set>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/raycast.hpp>
#include <strata/mapping/raycast_grid.hpp>

#include "mapping/scenes.hpp"

namespace strata::mapping {
namespace {

// The analytic room scanned from two places: walls, a table, a gallery, a pillar, and unknown
// shadows and surroundings.
MlsMap room_map() {
  const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
  const data::AnalyticScene room = data::demo_room_scene();
  MlsMap map;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(-2.0, 0.5, 0.6);
  insert_scan(map, data::simulate_scan(room, T, dirs, 30.0, 0.01, 1));
  T.translation() = Eigen::Vector3d(1.5, -1.0, 0.6);
  insert_scan(map, data::simulate_scan(room, T, dirs, 30.0, 0.01, 2));
  return map;
}

void expect_same(const RaycastResult& a, const RaycastResult& b, int ray) {
  ASSERT_EQ(a.hit.has_value(), b.hit.has_value()) << "ray " << ray;
  if (a.hit) {
    EXPECT_EQ(a.hit->cell, b.hit->cell) << "ray " << ray;
    EXPECT_EQ(a.hit->patch, b.hit->patch) << "ray " << ray;
    // A jump computes the crossing times by multiplication, the walk by accumulation.
    EXPECT_NEAR(a.hit->distance, b.hit->distance, 1e-9) << "ray " << ray;
  }
  EXPECT_EQ(a.unknown_cells, b.unknown_cells) << "ray " << ray;
}

TEST(RaycastGrid, GivesExactlyWhatRaycastGives) {
  const MlsMap map = room_map();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-8.0, 8.0), y(-6.0, 6.0), z(-0.5, 4.0), u(-1.0, 1.0);
  for (const int variant : {0, 1, 2}) {
    const bool count_unknown = variant != 1;
    RaycastParams p;
    p.count_unknown = count_unknown;
    if (variant == 2) p.vertical_foot = 0.0;  // the walls whose feet the room's shadows hid
    p.max_range = 12.0;
    const RaycastGrid grid(map, p);
    int hits = 0, skipped_above = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d o(x(rng), y(rng), i % 4 == 0 ? 0.6 : z(rng));
      Eigen::Vector3d d(u(rng), u(rng), 0.6 * u(rng));
      if (i % 50 == 0) d = Eigen::Vector3d(u(rng), 0.0, -0.3);  // axis-parallel in y
      const RaycastResult want = raycast(map, o, d, p);
      const RaycastResult got = grid.cast(o, d);
      expect_same(got, want, i);
      if (got.hit) {  // the patch hit, and its dense number, as the grid's lookups give them
        ASSERT_EQ(got.hit_patch, &map.patches(got.hit->cell)[got.hit->patch]) << i;
        ASSERT_EQ(got.hit_patch_id, grid.patch_id(got.hit->cell, got.hit->patch)) << i;
      } else {
        ASSERT_EQ(got.hit_patch, nullptr) << i;
        ASSERT_EQ(got.hit_patch_id, -1) << i;
      }
      hits += want.hit.has_value();
      skipped_above += !want.hit && o.z() > 3.0;
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(hits, 5000);
    EXPECT_GT(skipped_above, 100);
    // Another range per call.
    const Eigen::Vector3d o(-2.0, 0.5, 0.6), d(1.0, 0.2, 0.05);
    RaycastParams shorter = p;
    shorter.max_range = 3.0;
    expect_same(grid.cast(o, d, 3.0), raycast(map, o, d, shorter), -1);
  }
}

TEST(RaycastGrid, CountsUnknownCellsOnlyUpToTheUnknownRange) {
  // Counting up to U is raycast() with range U (when it hits nothing before U); the hit is the
  // one within the full range.
  const MlsMap map = room_map();
  const RaycastGrid grid(map);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-7.0, 7.0), y(-5.0, 5.0), u(-1.0, 1.0), r(0.5, 15.0);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d o(x(rng), y(rng), 0.6 + 2.0 * u(rng) * u(rng));
    const Eigen::Vector3d d(u(rng), u(rng), 0.5 * u(rng));
    const double U = r(rng);
    RaycastParams full, prefix;
    full.max_range = 20.0;
    prefix.max_range = U;
    const RaycastResult got = grid.cast(o, d, 20.0, U);
    // A unit direction taken as it is: the same walk.
    expect_same(grid.cast_unit(o, d.normalized(), 20.0, U), got, i);
    const RaycastResult want_hit = raycast(map, o, d, full);
    const RaycastResult want_unknown = raycast(map, o, d, prefix);
    ASSERT_EQ(got.hit.has_value(), want_hit.hit.has_value()) << i;
    if (got.hit) {
      EXPECT_EQ(got.hit->cell, want_hit.hit->cell) << i;
      EXPECT_NEAR(got.hit->distance, want_hit.hit->distance, 1e-9) << i;
    }
    if (!want_unknown.hit) {
      EXPECT_EQ(got.unknown_cells, want_unknown.unknown_cells) << i;
      ++checked;
    }
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(checked, 1000);
  // U beyond the range changes nothing.
  const Eigen::Vector3d o(-2.0, 0.5, 0.6), d(1.0, 0.3, 0.2);
  EXPECT_EQ(grid.cast(o, d, 12.0, 50.0).unknown_cells, grid.cast(o, d).unknown_cells);
}

TEST(RaycastGrid, NumbersEveryPatchOnce) {
  const MlsMap map = room_map();
  const RaycastGrid grid(map);
  EXPECT_EQ(grid.patch_count(), map.patch_count());
  std::set<std::int64_t> ids;
  map.for_each_cell([&](CellIndex c, PatchRange r) {
    EXPECT_EQ(grid.patches(c).size(), r.size());
    for (int i = 0; i < r.size(); ++i) ids.insert(grid.patch_id(c, i));
    EXPECT_EQ(grid.patch_id(c, r.size()), -1);
  });
  EXPECT_EQ(ids.size(), map.patch_count());
  EXPECT_EQ(*ids.begin(), 0);
  EXPECT_EQ(*ids.rbegin(), static_cast<std::int64_t>(map.patch_count()) - 1);
  EXPECT_EQ(grid.patch_id({100000, 0}, 0), -1);
  EXPECT_EQ(grid.revision(), map.revision());
}

TEST(RaycastGrid, EmptyMapAndBadInput) {
  const MlsMap map;
  const RaycastGrid grid(map);
  const RaycastResult r = grid.cast({0, 0, 1}, {1, 0, 0});
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.unknown_cells, raycast(map, {0, 0, 1}, {1, 0, 0}).unknown_cells);
  EXPECT_THROW(grid.cast({0, 0, 1}, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(grid.cast_unit({0, 0, 1}, {1, 1, 0}, 5.0, 5.0), std::invalid_argument);
  EXPECT_THROW(grid.cast_unit({0, 0, 1}, {0.999, 0, 0}, 5.0, 5.0), std::invalid_argument);
  EXPECT_THROW(grid.cast_unit({NAN, 0, 1}, {1, 0, 0}, 5.0, 5.0), std::invalid_argument);
  EXPECT_EQ(grid.cast_unit({0, 0, 1}, {1, 0, 0}, 5.0, 5.0).unknown_cells,
            grid.cast({0, 0, 1}, {1, 0, 0}, 5.0, 5.0).unknown_cells);
  RaycastParams bad;
  bad.max_range = -1;
  EXPECT_THROW(RaycastGrid(map, bad), std::invalid_argument);
}

}  // namespace
}  // namespace strata::mapping
