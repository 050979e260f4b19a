#include <gtest/gtest.h>

#include <set>
#include <strata/exploration/candidates.hpp>
#include <strata/exploration/scan_rays.hpp>
#include <strata/mapping/raycast.hpp>

#include "exploration/exploration_fixtures.hpp"
#include "mapping/terrain.hpp"

namespace strata::exploration {
namespace {

struct Generated {
  FrontierClusters clusters;
  std::optional<TravelCosts> costs;
  CandidateSet set;
};

Generated generate(const test::ScannedWorld& w, const Eigen::Isometry3d& robot,
                   const CandidateParams& p = {}) {
  Generated g;
  g.clusters = cluster_frontiers(w.map, w.layer);
  g.costs = compute_travel_costs(w.map, w.traversability,
                                 robot * Eigen::Vector3d(0, 0, test::pioneer().ground_z()));
  EXPECT_TRUE(g.costs.has_value());
  if (!g.costs) return g;
  const mapping::RaycastGrid grid(w.map);
  g.set = generate_candidates(grid, w.layer, g.clusters, w.traversability, *g.costs,
                              sensor_height(test::pioneer()), p);
  return g;
}

TEST(Candidates, LieOnReachableTraversablePatchesWithLineOfSightAndSeeUnseenArea) {
  const test::ScannedWorld& w = test::room_with_door();
  const Generated g = generate(w, test::on_floor(0.5, 0.2));
  ASSERT_FALSE(g.clusters.clusters.empty());
  const std::vector<Candidate>& cands = g.set.candidates;
  ASSERT_GT(cands.size(), 10u);
  const double h = sensor_height(test::pioneer());
  bool near_door = false;
  std::size_t corners = 0;
  for (const Candidate& c : cands) {
    const mapping::Patch& p = w.map.patches(c.patch.cell)[c.patch.index];
    EXPECT_GT(*w.traversability.value(c.patch), 0.0f);
    ASSERT_TRUE(g.costs->cost(c.patch));
    EXPECT_DOUBLE_EQ(c.travel_cost, *g.costs->cost(c.patch));
    EXPECT_NEAR(c.sensor.z(), p.mean + h, 1e-6);
    EXPECT_NEAR((c.sensor.head<2>() - w.map.cell_center(c.patch.cell)).norm(), 0.0, 1e-9);
    EXPECT_GE(c.unseen_area, 0.5 - 1e-9);
    EXPECT_GE(c.beams, 1u);
    // Its frontier patch is frontier, belongs to the stated cluster, and is in sight.
    EXPECT_EQ(w.layer.state(c.frontier), PatchState::frontier);
    ASSERT_LT(c.cluster, g.clusters.clusters.size());
    const auto& members = g.clusters.clusters[c.cluster].patches;
    EXPECT_NE(std::find(members.begin(), members.end(), c.frontier), members.end());
    const Eigen::Vector2d fxy = w.map.cell_center(c.frontier.cell);
    const Eigen::Vector3d target(fxy.x(), fxy.y(),
                                 w.map.patches(c.frontier.cell)[c.frontier.index].mean + 0.02);
    mapping::RaycastParams rp;
    rp.max_range = (target - c.sensor).norm();
    const Eigen::Vector3d v = target - c.sensor;
    const mapping::RaycastResult r = mapping::raycast(w.map, c.sensor, v, rp);
    const bool free =
        !r.hit || r.hit->cell == c.frontier.cell || r.hit->distance >= rp.max_range - 0.05;
    // Lines between cell centres at exactly 45 degrees pass through cell corners, where
    // raycast() may take either neighbour (its documentation); the grid's walk decides there.
    const bool corner = std::abs(std::abs(v.x()) - std::abs(v.y())) < 1e-9;
    EXPECT_TRUE(free || corner) << "candidate " << c.sensor.transpose();
    if (!free && corner) {
      const auto gr = mapping::RaycastGrid(w.map).cast(c.sensor, v, rp.max_range);
      EXPECT_TRUE(!gr.hit || gr.hit->cell == c.frontier.cell ||
                  gr.hit->distance >= rp.max_range - 0.05);
      ++corners;
    }
    near_door = near_door || (c.sensor.head<2>() - Eigen::Vector2d(3.1, 0.0)).norm() < 1.5;
  }
  EXPECT_TRUE(near_door);
  EXPECT_LT(corners, cands.size() / 10 + 1);
  // Merged per cell and level: no patch twice, and deterministic order.
  std::set<std::tuple<int, int, int>> seen;
  for (const Candidate& c : cands)
    EXPECT_TRUE(seen.insert({c.patch.cell.x, c.patch.cell.y, c.patch.index}).second);
  const Generated again = generate(w, test::on_floor(0.5, 0.2));
  ASSERT_EQ(again.set.candidates.size(), cands.size());
  EXPECT_EQ(again.set.candidates.front().patch, cands.front().patch);
  EXPECT_EQ(g.set.stats.merged,
            cands.size() + g.set.stats.no_line_of_sight + g.set.stats.too_little_unseen);
  EXPECT_EQ(g.set.stats.beams, g.set.stats.sources * 16u * 5u);
  std::size_t every_other = 0;  // frontier_stride 2: patches 0, 2, 4, ... of each cluster
  for (const auto& cl : g.clusters.clusters) every_other += (cl.patches.size() + 1) / 2;
  EXPECT_EQ(g.set.stats.sources, every_other);
}

TEST(Candidates, AMapWithNothingLeftToSeeGivesNone) {
  const test::ScannedWorld& w = test::closed_room();
  const Generated g = generate(w, test::on_floor(1.5, 1.0));
  EXPECT_TRUE(g.set.candidates.empty()) << g.set.candidates.size() << " candidates";
}

TEST(Candidates, RaysThroughAGapInTheFloorDoNotCountTheUnknownBeneathIt) {
  // The closed room, fully seen, with a 0.3 x 0.3 m gap cut in its floor 0.6 m east of a
  // candidate: the fan's steepest rays (-40 degrees) reach the floor there.
  mapping::MlsMap map = test::closed_room().map;
  std::vector<mapping::CellEdit> gap;
  for (int x = 5; x < 8; ++x) {
    for (int y = -2; y < 1; ++y) gap.push_back({{x, y}, {}});
  }
  ExplorationLayer layer = test::closed_room().layer;
  layer.update(map, mapping::apply_edits(map, gap));
  const mapping::RaycastGrid grid(map);
  Candidate c;
  c.patch = {{0, 0}, 0};
  ASSERT_EQ(map.patches(c.patch.cell).size(), 1);
  const double ground = map.patches(c.patch.cell)[0].mean;
  c.sensor = Eigen::Vector3d(0.05, 0.05, ground + sensor_height(test::pioneer()));
  c.found_from = {{mapping::PatchRef{{4, 0}, 0}, 0}};  // the floor beside the gap, in sight
  CandidateParams p;
  EXPECT_EQ(confirm_candidate(grid, layer, c, p), CandidateCheck::too_little_unseen)
      << c.unseen_area << " m^2";
  // Rays that ran on beneath the floor would count the cells under it and, deeper than the
  // walls' feet, the unknown outside the room.
  p.unseen_depth = 1e9;
  EXPECT_EQ(confirm_candidate(grid, layer, c, p), CandidateCheck::kept);
  EXPECT_GE(c.unseen_area, 0.5 - 1e-9);
  p.unseen_depth = -1.0;
  EXPECT_FALSE(validate(p).empty());
}

TEST(Candidates, GroundSeenButNotYetExploredIsUnseenArea) {
  // The closed room holds no unknown cell a fan could cross. Fully explored, a candidate in its
  // middle sees nothing new; with the same room measured roughly (sigma 0.2 m, not explored),
  // the patches its rays would hit are what a scan there would bring.
  const test::ScannedWorld& w = test::closed_room();
  const auto candidate_at_centre = [](const mapping::MlsMap& map) {
    Candidate c;
    c.patch = {{0, 0}, 0};
    c.sensor = Eigen::Vector3d(0.05, 0.05,
                               map.patches(c.patch.cell)[0].mean + sensor_height(test::pioneer()));
    c.found_from = {{mapping::PatchRef{{4, 0}, 0}, 0}};
    return c;
  };
  Candidate seen = candidate_at_centre(w.map);
  EXPECT_EQ(confirm_candidate(mapping::RaycastGrid(w.map), w.layer, seen, {}),
            CandidateCheck::too_little_unseen);

  mapping::MlsMap rough = w.map;
  std::vector<mapping::CellEdit> edits;
  rough.for_each_cell([&](mapping::CellIndex cell, mapping::PatchRange patches) {
    if (cell == mapping::CellIndex{0, 0}) return;
    std::vector<mapping::Patch> ps(patches.begin(), patches.end());
    for (mapping::Patch& p : ps) p.variance = 0.04f;
    edits.push_back({cell, ps});
  });
  mapping::apply_edits(rough, edits);
  FrontierParams no_stagnation;
  no_stagnation.stagnation_observations = 0;
  ExplorationLayer layer(no_stagnation);
  layer.recompute(rough);
  Candidate c = candidate_at_centre(rough);
  EXPECT_EQ(confirm_candidate(mapping::RaycastGrid(rough), layer, c, {}), CandidateCheck::kept);
  EXPECT_GE(c.unseen_area, 0.5 - 1e-9);
}

TEST(Candidates, UnseenAreaThresholdAndStrideThinThem) {
  const test::ScannedWorld& w = test::room_with_door();
  const Generated all = generate(w, test::on_floor(0.5, 0.2));  // every other frontier patch
  CandidateParams strict;
  strict.min_unseen_area = 1e4;  // more than the fans can ever see
  strict.unseen_azimuths = 8;
  const Generated none = generate(w, test::on_floor(0.5, 0.2), strict);
  EXPECT_TRUE(none.set.candidates.empty());
  EXPECT_EQ(none.set.stats.too_little_unseen,
            none.set.stats.merged - none.set.stats.no_line_of_sight);
  CandidateParams sparse;
  sparse.frontier_stride = 4;
  const Generated fewer = generate(w, test::on_floor(0.5, 0.2), sparse);
  EXPECT_LE(fewer.set.stats.sources, all.set.stats.sources / 2 + all.clusters.clusters.size());
  EXPECT_LT(fewer.set.stats.sources, all.set.stats.sources);
  EXPECT_LE(fewer.set.candidates.size(), all.set.candidates.size());
  CandidateParams bad;
  bad.beam_elevations.clear();
  EXPECT_THROW(generate(w, test::on_floor(0.5, 0.2), bad), std::invalid_argument);
}

// The end of a ramp as the road sees it (campus.sdf's bridge): a plank rising at 14 degrees
// along x, one vertical patch per cell (its top and underside), ends at an abutment's face whose
// top is the plank's underside, 0.2 m below the plank's end; the deck beyond is unknown. The
// face is the frontier. Beams from its own top would run into the plank a cell away; from its
// view height (the plank's end) they find viewpoints up the ramp, with the face in sight.
TEST(Candidates, AFrontierBelowTheGroundBesideItIsSeenFromThatGround) {
  constexpr int kFace = 80;
  const float slope = std::tan(static_cast<float>(14.0 * M_PI / 180.0));
  const auto plank = [&](int x) { return 0.1f * static_cast<float>(x - 30) * slope; };
  const mapping::MlsMap map = mapping::test::terrain(0, kFace + 1, 0, 40, [&](int x, int) {
    using mapping::test::wall_patch;
    if (x < 30) return std::vector<mapping::Patch>{mapping::test::surface_patch(0.0f)};
    if (x < kFace) return std::vector<mapping::Patch>{wall_patch(plank(x) - 0.2f, plank(x))};
    return std::vector<mapping::Patch>{wall_patch(0.0f, plank(kFace - 1) - 0.2f)};
  });
  ExplorationLayer layer;
  layer.recompute(map);
  const mapping::PatchRef face{{kFace, 20}, 0};
  ASSERT_EQ(layer.state(face), PatchState::frontier);
  EXPECT_NEAR(frontier_view_height(map, layer, face), plank(kFace - 1), 1e-6);
  EXPECT_NEAR(frontier_view_height(map, layer, {{29, 20}, 0}), 0.0, 1e-6);  // a floor patch
  const mapping::TraversabilityMap traversability = mapping::compute_traversability(map);
  const FrontierClusters clusters = cluster_frontiers(map, layer);
  const std::optional<TravelCosts> costs =
      compute_travel_costs(map, traversability, {1.05, 2.05, 0.0});
  ASSERT_TRUE(costs);
  const mapping::RaycastGrid grid(map);
  const CandidateSet set = generate_candidates(grid, layer, clusters, traversability, *costs,
                                               sensor_height(test::pioneer()));
  std::size_t up_the_ramp = 0;
  for (const Candidate& c : set.candidates) {
    if (c.frontier.cell.x == kFace && c.patch.cell.x >= 50) ++up_the_ramp;
  }
  EXPECT_GT(up_the_ramp, 0u);
}

TEST(Candidates, SamplingIsUniformWithoutReplacementAndSeeded) {
  EXPECT_EQ(sample_candidates(5, 50, 1), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  const auto a = sample_candidates(200, 50, 7), b = sample_candidates(200, 50, 7),
             c = sample_candidates(200, 50, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  ASSERT_EQ(a.size(), 50u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(std::set<std::size_t>(a.begin(), a.end()).size(), 50u);
  EXPECT_LT(a.back(), 200u);
  // Each of 20 candidates is picked in about half of 4000 samples of 10.
  std::vector<int> picked(20, 0);
  for (std::uint64_t s = 0; s < 4000; ++s) {
    for (const std::size_t i : sample_candidates(20, 10, s)) ++picked[i];
  }
  for (const int n : picked) EXPECT_NEAR(n, 2000, 150);
}

}  // namespace
}  // namespace strata::exploration
