#include <gtest/gtest.h>

#include <strata/exploration/frontier_clusters.hpp>
#include <strata/mapping/map_delta.hpp>

#include "mapping/terrain.hpp"

namespace strata::exploration {
namespace {

using mapping::MlsMap;
using mapping::Patch;
using mapping::test::surface_patch;
using mapping::test::terrain;

ExplorationLayer layer_for(const MlsMap& map) {
  ExplorationLayer layer;
  layer.update(map, mapping::full_delta(0, map.revision()));
  return layer;
}

TEST(FrontierClusters, BorderRingAndARingAroundAHoleAreTwoClusters) {
  // 20 x 10 cells of floor with one unknown cell at (10, 5): the 56 border cells form one
  // frontier ring, the 8 cells around the hole (7 neighbours each) another.
  const MlsMap map = terrain(0, 20, 0, 10, [](int x, int y) {
    return x == 10 && y == 5 ? std::vector<Patch>{} : std::vector<Patch>{surface_patch(0)};
  });
  const ExplorationLayer layer = layer_for(map);
  const FrontierClusters all = cluster_frontiers(map, layer);
  ASSERT_EQ(all.clusters.size(), 2u);
  EXPECT_EQ(all.clusters[0].patches.size(), 56u);  // largest first
  EXPECT_EQ(all.clusters[1].patches.size(), 8u);
  EXPECT_EQ(all.patches(), 64u);
  EXPECT_EQ(all.dropped_clusters, 0u);
  EXPECT_NEAR(all.clusters[1].centroid.x(), 1.05, 1e-9);  // centred on the hole's cell centre
  EXPECT_NEAR(all.clusters[1].centroid.y(), 0.55, 1e-9);
  EXPECT_NEAR(all.clusters[0].centroid.x(), 1.0, 1e-9);  // the ring's centre

  // A minimum of 9 patches drops the ring around the hole.
  FrontierParams p;
  p.min_frontier_cluster = 9;
  const FrontierClusters big = cluster_frontiers(map, layer, p);
  ASSERT_EQ(big.clusters.size(), 1u);
  EXPECT_EQ(big.clusters[0].patches.size(), 56u);
  EXPECT_EQ(big.dropped_clusters, 1u);
  EXPECT_EQ(big.dropped_patches, 8u);
}

TEST(FrontierClusters, LevelsOfMultiLevelTerrainAreNotJoined) {
  // A road of 10 x 10 cells and a deck at 1 m over x 3..6: the deck's frontier (its x = 3 and
  // x = 6 columns, 10 each, and the ends of x = 4, 5) touches the road's border ring at the
  // corners in plan view, but the levels are no neighbours: two clusters, 36 and 24 patches.
  const MlsMap map = terrain(0, 10, 0, 10, [](int x, int) {
    std::vector<Patch> cell{surface_patch(0)};
    if (x >= 3 && x <= 6) cell.push_back(surface_patch(1.0f));
    return cell;
  });
  const FrontierClusters c = cluster_frontiers(map, layer_for(map));
  ASSERT_EQ(c.clusters.size(), 2u);
  EXPECT_EQ(c.clusters[0].patches.size(), 36u);
  EXPECT_EQ(c.clusters[1].patches.size(), 24u);
  for (const auto& ref : c.clusters[1].patches) EXPECT_EQ(ref.index, 1);
  EXPECT_NEAR(c.clusters[1].centroid.z(), 1.0, 1e-6);
}

TEST(FrontierClusters, NoFrontierNoCluster) {
  // Every patch unexplored (a single row has no patch with 8 neighbours): no frontier at all.
  const MlsMap map =
      terrain(0, 10, 0, 1, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  const FrontierClusters c = cluster_frontiers(map, layer_for(map));
  EXPECT_TRUE(c.clusters.empty());
  EXPECT_EQ(c.dropped_clusters, 0u);
  const MlsMap empty;
  EXPECT_TRUE(cluster_frontiers(empty, layer_for(empty)).clusters.empty());
}

}  // namespace
}  // namespace strata::exploration
