// Revisions and deltas (DESIGN.md 2): every change raises the revision and says what it did, and a
// layer updated from deltas equals a full recomputation.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/cell_region.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/traversability.hpp>

#include "scenes.hpp"
#include "test_support.hpp"

namespace strata::mapping {
namespace {

using test::append;
using test::flat;
using test::scan_from_world;
using test::wall_x;

Patch flat_patch(float z) {
  Patch p;
  p.mean = z;
  p.variance = 1e-4f;
  return p;
}

// The delta add_cell would record for the whole change from `before` to `after`, cell by cell.
std::map<std::pair<int, int>, std::vector<int>> mapping_of(const MapDelta& d) {
  std::map<std::pair<int, int>, std::vector<int>> m;
  for (std::size_t i = 0; i < d.size(); ++i) {
    auto& v = m[{d.cells[i].x, d.cells[i].y}];
    for (int k = 0; k < d.old_count(i); ++k) v.push_back(d.new_index(i, k));
  }
  return m;
}

TEST(MapDelta, InsertionRaisesTheRevisionOnceAndNamesEveryTouchedCell) {
  MlsMap map;
  const std::uint64_t r0 = map.revision();
  const InsertStats st =
      insert_scan(map, scan_from_world(flat(0.0f, 1.0f, 0.0f, 0.5f, 0.0f), {0, 0, 1}));
  EXPECT_EQ(st.delta.base_revision, r0);
  EXPECT_EQ(st.delta.revision, r0 + 1);
  EXPECT_EQ(map.revision(), r0 + 1);
  EXPECT_FALSE(st.delta.full);
  EXPECT_EQ(st.delta.size(), 50u);  // 10 x 5 cells
  for (std::size_t i = 0; i < st.delta.size(); ++i) {
    EXPECT_EQ(st.delta.old_count(i), 0);
    EXPECT_EQ(st.delta.new_count[i], 1);
  }
  const InsertStats none = insert_scan(map, data::Scan{});
  EXPECT_TRUE(none.delta.empty());
  EXPECT_EQ(none.delta.revision, map.revision());
}

TEST(MapDelta, OldPatchesMapToWhatTheyBecame) {
  MlsMap map;
  // Cell (0, 0): floor at 0 and a shelf at 0.5; cell (1, 0): floor only.
  std::vector<Eigen::Vector3f> pts{
      {0.05f, 0.05f, 0.0f}, {0.05f, 0.05f, 0.5f}, {0.15f, 0.05f, 0.0f}};
  insert_scan(map, scan_from_world(pts, {0, 0, 1}));
  ASSERT_EQ(map.patches({0, 0}).size(), 2);
  // A box front between them joins them into one vertical patch; the floor of (1, 0) only gets a
  // Kalman update; (2, 0) is new.
  std::vector<Eigen::Vector3f> more{
      {0.05f, 0.05f, 0.2f}, {0.15f, 0.05f, 0.001f}, {0.25f, 0.05f, 0.0f}};
  const InsertStats st = insert_scan(map, scan_from_world(more, {0, 0, 1}));
  ASSERT_EQ(map.patches({0, 0}).size(), 1);
  const auto m = mapping_of(st.delta);
  EXPECT_EQ(m.at({0, 0}), (std::vector<int>{0, 0}));  // merged
  EXPECT_EQ(m.at({1, 0}), (std::vector<int>{0}));
  EXPECT_EQ(m.at({2, 0}), (std::vector<int>{}));
}

TEST(MapDelta, EditsClearAndReplaceCellsAsOneChange) {
  MlsMap map;
  const Patch two[2] = {flat_patch(0.0f), flat_patch(2.0f)};
  map.set_patches({3, 4}, two, 2);
  const std::uint64_t r = map.revision();
  const MapDelta d =
      apply_edits(map, {{{3, 4}, {flat_patch(2.02f)}}, {{5, 5}, {}}, {{6, 6}, {flat_patch(1.0f)}}});
  EXPECT_EQ(d.base_revision, r);
  EXPECT_EQ(d.revision, r + 1);
  EXPECT_EQ(map.patches({3, 4}).size(), 1);
  EXPECT_TRUE(map.patches({5, 5}).empty());
  const auto m = mapping_of(d);
  EXPECT_EQ(m.at({3, 4}), (std::vector<int>{MapDelta::kVanished, 0}));  // the floor is gone
  EXPECT_EQ(m.at({6, 6}), (std::vector<int>{}));
}

TEST(MapDelta, ComposedDeltasMapThroughBothChanges) {
  MlsMap map;
  std::vector<Eigen::Vector3f> a = flat(0.0f, 0.6f, 0.0f, 0.6f, 0.0f);
  append(a, flat(0.0f, 0.6f, 0.0f, 0.6f, 0.5f, 0.05f));  // a shelf over the floor
  insert_scan(map, scan_from_world(a, {0, 0, 2}));
  const MlsMap before = map;
  std::vector<Eigen::Vector3f> b = wall_x(0.25f, 0.0f, 0.6f, 0.0f, 0.5f);  // joins them in one row
  const InsertStats s1 = insert_scan(map, scan_from_world(b, {0, 0, 2}));
  const InsertStats s2 =
      insert_scan(map, scan_from_world(flat(0.4f, 1.0f, 0.0f, 0.6f, 0.0f), {0, 0, 2}));
  const MapDelta c = compose(s1.delta, s2.delta);
  EXPECT_EQ(c.base_revision, s1.delta.base_revision);
  EXPECT_EQ(c.revision, s2.delta.revision);
  ASSERT_FALSE(c.full);
  // The same as recording the whole change at once.
  MapDelta direct;
  for (const CellIndex cell : c.cells) {
    const PatchRange o = before.patches(cell), n = map.patches(cell);
    direct.add_cell(cell, o.begin(), o.size(), n.begin(), n.size(),
                    static_cast<float>(map.params().gap));
  }
  EXPECT_EQ(mapping_of(c), mapping_of(direct));
  EXPECT_GT(c.size(), s1.delta.size());
  // Out of order: full.
  EXPECT_TRUE(compose(s2.delta, s1.delta).full);
}

TEST(MapDelta, ReplacingTheMapIsAFullChangePastBothRevisions) {
  MlsMap map, rebuilt;
  insert_scan(map, scan_from_world(flat(0.0f, 1.0f, 0.0f, 1.0f, 0.0f), {0, 0, 1}));
  for (int k = 0; k < 3; ++k)
    insert_scan(rebuilt, scan_from_world(flat(0.0f, 1.0f, 0.0f, 1.0f, 0.1f), {0, 0, 1}));
  const std::uint64_t r = std::max(map.revision(), rebuilt.revision());
  const MapDelta d = replace_map(map, rebuilt);
  EXPECT_TRUE(d.full);
  EXPECT_FALSE(d.follows(d.base_revision));
  EXPECT_EQ(map.revision(), r + 1);
  EXPECT_TRUE(map == rebuilt);
  MlsParams other;
  other.resolution = 0.2;
  EXPECT_THROW(replace_map(map, MlsMap(other)), std::invalid_argument);
}

// The traversability layer kept current from the deltas of a sequence of scans equals a full
// recomputation after every scan; a delta that skips a change makes it recompute.
void expect_layer_follows(MlsMap& map, const std::vector<data::Scan>& scans,
                          const InsertParams& ip) {
  TraversabilityMap layer = compute_traversability(map);
  MapDelta skipped;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const InsertStats st = insert_scan(map, scans[k], ip);
    if (k == 1) {
      skipped = st.delta;  // the layer misses this one
      continue;
    }
    update_traversability(layer, map, st.delta);
    EXPECT_EQ(layer.revision, map.revision());
    EXPECT_TRUE(layer == compute_traversability(map)) << "after scan " << k;
  }
  EXPECT_GT(layer.size(), 1000u);
}

TEST(MapDelta, TraversabilityFromDeltasOfSimulatedScansEqualsRecomputation) {
  const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
  const data::AnalyticScene room = data::demo_room_scene();
  std::vector<data::Scan> scans;
  for (int k = 0; k < 4; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(-2.0 + 1.2 * k, -0.5 + 0.4 * k, 0.6);
    scans.push_back(
        data::simulate_scan(room, pose, dirs, 30.0, 0.01, 10 + static_cast<unsigned>(k)));
  }
  MlsMap map;
  expect_layer_follows(map, scans, {});
}

TEST(MapDelta, TraversabilityFromDeltasOfThe3dtkScansEqualsRecomputation) {
  const auto dir = strata::test::shared_data("3dtk_dat_three_scans");
  if (!dir) GTEST_SKIP() << strata::test::missing_data_message("3dtk_dat_three_scans");
  InsertParams ip;
  ip.min_range = data::kThreeDtkMinRange;
  ip.max_range = data::kThreeDtkMaxRange;
  std::vector<data::Scan> scans;
  for (int i : data::list_3dtk_scans(*dir)) scans.push_back(data::read_3dtk_scan(*dir, i));
  MlsMap map;
  expect_layer_follows(map, scans, ip);
}

}  // namespace
}  // namespace strata::mapping

namespace strata::mapping {
namespace {

TEST(CellRegion, DilationIsTheChebyshevNeighbourhoodOnce) {
  const std::vector<CellIndex> cells{{0, 0}, {1, 0}, {10, -3}};
  const std::vector<CellIndex> d = dilate_cells(cells, 2);
  std::set<std::pair<int, int>> want;
  for (const CellIndex c : cells) {
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) want.insert({c.y + dy, c.x + dx});
    }
  }
  std::vector<std::pair<int, int>> got;
  for (const CellIndex c : d) got.emplace_back(c.y, c.x);
  const std::vector<std::pair<int, int>> expected(want.begin(), want.end());
  EXPECT_EQ(got, expected);  // row by row, once
  EXPECT_EQ(dilate_cells(cells, 0).size(), 3u);
  EXPECT_TRUE(dilate_cells({}, 3).empty());
  EXPECT_THROW(dilate_cells(cells, -1), std::invalid_argument);
  // Cells kilometres apart take the sparse path and give the same answer.
  const std::vector<CellIndex> far{{0, 0}, {100000, 100000}};
  EXPECT_EQ(dilate_cells(far, 1).size(), 18u);
}

}  // namespace
}  // namespace strata::mapping
