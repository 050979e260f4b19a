#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <strata/mapping/traversability.hpp>
#include <strata/viewer/patch_blocks.hpp>

#include "viewer/fixtures.hpp"

namespace strata::viewer {
namespace {

using mapping::CellIndex;
using mapping::Patch;

/// Every patch of the map lies in exactly one box, at the box's top within the tolerance.
void expect_partition(const mapping::MlsMap& map, const std::vector<Block>& blocks,
                      double tolerance) {
  std::map<std::pair<int, int>, int> covered;  // cell -> boxes over it
  std::size_t patches = 0;
  for (const Block& b : blocks) {
    patches += b.patches;
    EXPECT_EQ(b.patches, static_cast<std::uint32_t>(b.w) * b.h);
    // A box never crosses a tile.
    EXPECT_EQ(b.x0 >> map.tile_log2(), (b.x0 + b.w - 1) >> map.tile_log2());
    EXPECT_EQ(b.y0 >> map.tile_log2(), (b.y0 + b.h - 1) >> map.tile_log2());
    for (int y = b.y0; y < b.y0 + b.h; ++y) {
      for (int x = b.x0; x < b.x0 + b.w; ++x) {
        ++covered[std::make_pair(x, y)];
        bool near = false;
        for (const Patch& p : map.patches({x, y}))
          near |= std::abs(p.mean - b.top) <= tolerance + 1e-6;
        EXPECT_TRUE(near) << "cell " << x << "," << y << " has no patch near the box top " << b.top;
      }
    }
  }
  EXPECT_EQ(patches, map.patch_count());
  map.for_each_cell([&](CellIndex c, mapping::PatchRange r) {
    const int boxes = covered[std::make_pair(c.x, c.y)];
    EXPECT_EQ(boxes, r.size()) << "cell " << c.x << "," << c.y;
  });
}

TEST(PatchBlocks, AFlatFloorBecomesOneBoxPerTile) {
  const mapping::MlsMap map = test::flat_map(64, 64, [](int, int) { return 0.0f; });
  const std::vector<Block> blocks = make_blocks(map, {});
  EXPECT_EQ(blocks.size(), 4u);  // 2 x 2 tiles of 32 x 32 cells
  expect_partition(map, blocks, 0.0);
  for (const Block& b : blocks) {
    EXPECT_EQ(b.w, 32);
    EXPECT_FLOAT_EQ(b.top, 0.0f);
    EXPECT_FLOAT_EQ(b.bottom, -0.05f);  // the slab
    EXPECT_FALSE(b.vertical);
  }
}

TEST(PatchBlocks, TopsWithinTheToleranceMergeAndOthersDoNot) {
  // A ramp rising 1 cm per cell along x.
  const mapping::MlsMap map =
      test::flat_map(32, 8, [](int x, int) { return 0.01f * static_cast<float>(x); });
  BlockParams p;
  p.height_tolerance = 0.025;
  const std::vector<Block> merged = make_blocks(map, {}, p);
  expect_partition(map, merged, p.height_tolerance);
  EXPECT_EQ(merged.size(), 11u);  // strips of 3 cells (0, 1, 2 cm above the first), one of 2
  p.height_tolerance = 0.0;
  const std::vector<Block> exact = make_blocks(map, {}, p);
  expect_partition(map, exact, 0.0);
  EXPECT_EQ(exact.size(), 32u);
}

TEST(PatchBlocks, LevelsTraversabilityAndStatesStaySeparate) {
  // A bridge: ground everywhere, a deck 2 m up over x in [10, 20).
  mapping::MlsMap map = test::flat_map(32, 32, [](int, int) { return 0.0f; });
  for (int y = 0; y < 32; ++y) {
    for (int x = 10; x < 20; ++x) {
      Patch two[2];
      two[0].mean = 0.0f;
      two[1].mean = 2.0f;
      two[0].variance = two[1].variance = 1e-4f;
      map.set_patches({x, y}, two, 2);
    }
  }
  const mapping::TraversabilityMap t = mapping::compute_traversability(map);
  PatchAttributes a;
  a.traversability = &t;
  a.state = [](mapping::PatchRef r) {
    return r.cell.y < 16 ? mapping::ExplorationState::explored
                         : mapping::ExplorationState::frontier;
  };
  const std::vector<Block> blocks = make_blocks(map, a);
  expect_partition(map, blocks, 0.02);
  for (const Block& b : blocks) {
    EXPECT_TRUE(b.y0 + b.h <= 16 || b.y0 >= 16) << "a box spans two states";
    for (int y = b.y0; y < b.y0 + b.h; ++y) {
      for (int x = b.x0; x < b.x0 + b.w; ++x) {
        const mapping::PatchRange r = map.patches({x, y});
        const int level = b.top > 1.0f ? r.size() - 1 : 0;
        EXPECT_NEAR(*t.value({{x, y}, level}), b.traversability,
                    2 * 0.05 + 1e-6);  // both within 0.05 of the first
      }
    }
  }
  BlockParams bad;
  bad.max_side = 0;
  EXPECT_THROW(make_blocks(map, a, bad), std::invalid_argument);
}

TEST(PatchBlocks, VerticalPatchesMergeOnlyWithTheSameSpan) {
  mapping::MlsMap map;
  for (int y = 0; y < 10; ++y) {
    Patch wall;
    wall.mean = y < 5 ? 2.0f : 2.5f;
    wall.depth = wall.mean;
    wall.variance = 1e-4f;
    wall.set_vertical(true);
    map.set_patches({0, y}, &wall, 1);
  }
  const std::vector<Block> blocks = make_blocks(map, {});
  ASSERT_EQ(blocks.size(), 2u);
  for (const Block& b : blocks) {
    EXPECT_TRUE(b.vertical);
    EXPECT_EQ(b.h, 5);
    EXPECT_FLOAT_EQ(b.bottom, 0.0f);
  }
}

}  // namespace
}  // namespace strata::viewer
