#include <gtest/gtest.h>

#include <strata/data/analytic_scene.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_delta.hpp>

#include "mapping/terrain.hpp"

namespace strata::exploration {
namespace {

using mapping::CellIndex;
using mapping::MlsMap;
using mapping::Patch;
using mapping::PatchRef;
using mapping::test::surface_patch;
using mapping::test::terrain;
using mapping::test::wall_patch;

PatchState state_at(const ExplorationLayer& layer, int x, int y, int i = 0) {
  const auto s = layer.state({{x, y}, i});
  EXPECT_TRUE(s.has_value()) << "cell " << x << ", " << y;
  return s.value_or(PatchState::unexplored);
}

// A layer brought up to date with a map built without deltas (a full recomputation).
ExplorationLayer layer_for(const MlsMap& map, const FrontierParams& p = {}) {
  ExplorationLayer layer(p);
  layer.update(map, mapping::full_delta(0, map.revision()));
  return layer;
}

Patch patch_with_variance(float z, float variance) {
  Patch p = surface_patch(z);
  p.variance = variance;
  return p;
}

TEST(ExplorationLayer, BlockOfFloorIsExploredInsideAndFrontierAtItsBorder) {
  // 10 x 10 cells of floor measured to 1 cm: the 8 x 8 inner cells have 8 neighbours and are
  // explored; the 36 border cells have fewer and each touches an inner one.
  const MlsMap map =
      terrain(0, 10, 0, 10, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  const ExplorationLayer layer = layer_for(map);
  EXPECT_EQ(layer.size(), 100u);
  EXPECT_EQ(layer.count(PatchState::explored), 64u);
  EXPECT_EQ(layer.count(PatchState::frontier), 36u);
  EXPECT_EQ(layer.count(PatchState::unexplored), 0u);
  EXPECT_EQ(state_at(layer, 1, 1), PatchState::explored);
  EXPECT_EQ(state_at(layer, 0, 0), PatchState::frontier);  // its diagonal neighbour is inner
  EXPECT_EQ(state_at(layer, 9, 4), PatchState::frontier);
  EXPECT_EQ(layer.frontier_patches().size(), 36u);
  EXPECT_FALSE(layer.state({{20, 20}, 0}).has_value());
  EXPECT_FALSE(layer.state({{5, 5}, 1}).has_value());
}

TEST(ExplorationLayer, EntropyThresholdIsThatOfFiveCentimetres) {
  // Sigma 4.9 cm is explored, 5.1 cm is not (but next to explored cells it is frontier); a
  // patch two cells from any explored one stays unexplored.
  const MlsMap map = terrain(0, 12, 0, 12, [](int x, int y) {
    if (x == 4 && y == 4) return std::vector<Patch>{patch_with_variance(0, 0.049f * 0.049f)};
    if (x == 7 && y == 7) return std::vector<Patch>{patch_with_variance(0, 0.051f * 0.051f)};
    if (y >= 9) return std::vector<Patch>{patch_with_variance(0, 0.1f * 0.1f)};  // a rough band
    return std::vector<Patch>{surface_patch(0)};
  });
  const ExplorationLayer layer = layer_for(map);
  EXPECT_EQ(state_at(layer, 4, 4), PatchState::explored);
  EXPECT_EQ(state_at(layer, 7, 7), PatchState::frontier);
  EXPECT_EQ(state_at(layer, 5, 9), PatchState::frontier);     // touches y = 8, explored
  EXPECT_EQ(state_at(layer, 5, 10), PatchState::unexplored);  // all its neighbours are rough
}

TEST(ExplorationLayer, NeighboursFollowTheLevelsOfMultiLevelTerrain) {
  // A road at 0 m with a deck at 1.0 m above cells x 3..6: the deck's patches have neighbours
  // only on the deck, so its edge cells (x = 3 and 6) are frontier and its inner cells explored;
  // the road under it keeps all 8 neighbours.
  const MlsMap map = terrain(0, 10, 0, 10, [](int x, int) {
    std::vector<Patch> cell{surface_patch(0)};
    if (x >= 3 && x <= 6) cell.push_back(surface_patch(1.0f));
    return cell;
  });
  const ExplorationLayer layer = layer_for(map);
  EXPECT_EQ(state_at(layer, 4, 5, 0), PatchState::explored);
  EXPECT_EQ(state_at(layer, 4, 5, 1), PatchState::explored);
  EXPECT_EQ(state_at(layer, 3, 5, 1), PatchState::frontier);
  EXPECT_EQ(state_at(layer, 3, 5, 0), PatchState::explored);
  // A wall: its top is no neighbour of the floor beside it, so that floor has 5 neighbours.
  const MlsMap walled = terrain(0, 10, 0, 10, [](int x, int) {
    return std::vector<Patch>{x == 5 ? wall_patch(0.0f, 2.0f) : surface_patch(0)};
  });
  const ExplorationLayer w = layer_for(walled);
  EXPECT_EQ(state_at(w, 4, 5), PatchState::frontier);
  EXPECT_EQ(state_at(w, 3, 5), PatchState::explored);
  EXPECT_EQ(state_at(w, 5, 5), PatchState::unexplored);  // the wall: 2 neighbours, none explored
}

// Edits that re-measure one cell: an observation of its patch when the patch changes.
mapping::MapDelta remeasure(MlsMap& map, CellIndex c, float variance) {
  return mapping::apply_edits(map, {{c, {patch_with_variance(0, variance)}}});
}

TEST(ExplorationLayer, StagnationMakesAPatchExploredAfterThreeObservationsWithoutImprovement) {
  // Floor over x 0..9, y 0..4. Patch (5, 0) sits on the edge (5 neighbours): each re-measurement
  // lowers its variance (already below the threshold) without adding a neighbour.
  MlsMap map = terrain(0, 10, 0, 5, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  ExplorationLayer layer = layer_for(map);
  ASSERT_EQ(state_at(layer, 5, 0), PatchState::frontier);
  EXPECT_EQ(layer.history({{5, 0}, 0})->stagnation, 0);
  const float variances[] = {9e-5f, 8e-5f, 7e-5f};
  for (int k = 0; k < 3; ++k) {
    layer.update(map, remeasure(map, {5, 0}, variances[k]));
    EXPECT_EQ(layer.history({{5, 0}, 0})->stagnation, k + 1);
    EXPECT_EQ(state_at(layer, 5, 0), k < 2 ? PatchState::frontier : PatchState::explored) << k;
  }
  EXPECT_EQ(layer.revision(), map.revision());

  // The same patch again: the cell was touched, the patch did not change: no observation.
  layer.update(map, remeasure(map, {5, 0}, variances[2]));
  EXPECT_EQ(layer.history({{5, 0}, 0})->stagnation, 3);
  EXPECT_EQ(layer.history({{5, 0}, 0})->observations, 3);

  // A new neighbour is an improvement: patch (2, 0) stagnates once, then gains cell (2, -1).
  layer.update(map, remeasure(map, {2, 0}, 9e-5f));
  EXPECT_EQ(layer.history({{2, 0}, 0})->stagnation, 1);
  layer.update(map, mapping::apply_edits(map, {{{2, 0}, {patch_with_variance(0, 8e-5f)}},
                                               {{2, -1}, {surface_patch(0)}}}));
  EXPECT_EQ(layer.history({{2, 0}, 0})->stagnation, 0);
  EXPECT_EQ(layer.history({{2, 0}, 0})->neighbours, 6);
  EXPECT_EQ(layer.history({{2, -1}, 0})->observations, 1);  // the new patch: first observation

  // With the rule off the edge patch never becomes explored.
  FrontierParams off;
  off.stagnation_observations = 0;
  MlsMap map2 = terrain(0, 10, 0, 5, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  ExplorationLayer never = layer_for(map2, off);
  for (int k = 0; k < 5; ++k)
    never.update(map2, remeasure(map2, {5, 0}, 9e-5f - 1e-5f * static_cast<float>(k)));
  EXPECT_EQ(never.history({{5, 0}, 0})->stagnation, 5);
  EXPECT_EQ(state_at(never, 5, 0), PatchState::frontier);
}

TEST(ExplorationLayer, AFaceWhoseTopIsHiddenDoesNotStagnate) {
  // Ground at 1.2 m over x 0..4 (a ramp's end), then in x = 5 the face of the abutment under
  // it, seen from below: its top, 1.05 m, is where the plank hid it. Re-measured from below it
  // never improves, but a scan from the ground above would: it stays a frontier. A face level
  // with that ground stagnates as any patch does.
  for (const float face_top : {1.05f, 1.2f}) {
    MlsMap map = terrain(0, 6, 0, 5, [&](int x, int) {
      return std::vector<Patch>{x < 5 ? surface_patch(1.2f) : wall_patch(0.0f, face_top)};
    });
    ExplorationLayer layer = layer_for(map);
    ASSERT_EQ(state_at(layer, 5, 2), PatchState::frontier) << face_top;
    for (int k = 0; k < 4; ++k) {
      Patch p = wall_patch(0.0f, face_top);
      p.variance = 9e-5f - 1e-5f * static_cast<float>(k);
      layer.update(map, mapping::apply_edits(map, {{{5, 2}, {p}}}));
    }
    EXPECT_GE(layer.history({{5, 2}, 0})->stagnation, 3) << face_top;
    EXPECT_EQ(state_at(layer, 5, 2), face_top < 1.1f ? PatchState::frontier : PatchState::explored)
        << face_top;
    ExplorationLayer full = layer;  // the full path, with the same histories, agrees
    full.recompute(map);
    EXPECT_EQ(full, layer) << face_top;
  }
}

TEST(ExplorationLayer, ASurfaceWhoseTopWasSeenOnlyFromBelowIsNotExplored) {
  // A deck 1.2 m over the road: over x < 8 seen from above, over x >= 8 only its underside,
  // from the road, however well measured. Where the two meet the unknown top is a frontier, to
  // be looked at from above; further on the underside is judged as any patch (explored, being
  // well measured) until the frontier reaches it.
  const auto deck = [](bool seen_from_below) {
    Patch p = surface_patch(1.2f);
    p.set_top_seen_from_below(seen_from_below);
    return p;
  };
  MlsMap map = terrain(0, 14, 0, 7, [&](int x, int) {
    return std::vector<Patch>{surface_patch(0.0f), deck(x >= 8)};
  });
  ExplorationLayer layer = layer_for(map);
  EXPECT_EQ(state_at(layer, 6, 3, 1), PatchState::explored);
  EXPECT_EQ(state_at(layer, 8, 3, 1), PatchState::frontier);
  EXPECT_EQ(state_at(layer, 9, 3, 1), PatchState::explored);
  EXPECT_EQ(state_at(layer, 10, 3, 0), PatchState::explored);
  ExplorationLayer full_before = layer;
  full_before.recompute(map);
  EXPECT_EQ(full_before, layer);
  // A scan from above sees the tops: explored, through the incremental path as through the full.
  std::vector<mapping::CellEdit> edits;
  for (int x = 8; x < 14; ++x) {
    for (int y = 0; y < 7; ++y) edits.push_back({{x, y}, {surface_patch(0.0f), deck(false)}});
  }
  layer.update(map, mapping::apply_edits(map, edits));
  EXPECT_EQ(state_at(layer, 8, 3, 1), PatchState::explored);
  EXPECT_EQ(state_at(layer, 10, 3, 1), PatchState::explored);
  ExplorationLayer full = layer;
  full.recompute(map);
  EXPECT_EQ(full, layer);

  // A table top seen from below borders no known ground at its height: its patches are judged
  // as if its top had been seen (the edges a frontier for want of neighbours, as any surface's).
  const auto room = [&](bool seen_from_below) {
    return terrain(0, 12, 0, 12, [=](int x, int y) {
      std::vector<Patch> cell{surface_patch(0.0f)};
      if (x >= 4 && x < 8 && y >= 4 && y < 8) cell.push_back(deck(seen_from_below));
      return cell;
    });
  };
  const ExplorationLayer seen_from_below = layer_for(room(true)), seen = layer_for(room(false));
  int frontiers = 0;
  for (int x = 4; x < 8; ++x) {
    for (int y = 4; y < 8; ++y) {
      EXPECT_EQ(state_at(seen_from_below, x, y, 1), state_at(seen, x, y, 1)) << x << ", " << y;
      frontiers += state_at(seen_from_below, x, y, 1) == PatchState::frontier;
    }
  }
  EXPECT_EQ(frontiers, 12);  // the table's rim
}

TEST(ExplorationLayer, ANeighbourCountThatComesAndGoesImprovesOnlyOnce) {
  // Edge patch (2, 0) has 5 neighbours; cell (2, -1) below it is measured, cleared, measured...
  // (a wall's top seen a little higher, then lower). Only the first 6 beats the best so far, so
  // the patch stagnates from there on and is explored after three more observations; compared
  // with the previous observation instead, every 6 would restart the count.
  MlsMap map = terrain(0, 10, 0, 5, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  ExplorationLayer layer = layer_for(map);
  float v = 9e-5f;
  const auto observe = [&](bool with_neighbour) {
    v -= 1e-5f;  // the patch itself changes: an observation
    std::vector<Patch> below;
    if (with_neighbour) below.push_back(surface_patch(0));
    layer.update(
        map, mapping::apply_edits(map, {{{2, 0}, {patch_with_variance(0, v)}}, {{2, -1}, below}}));
  };
  observe(true);
  EXPECT_EQ(layer.history({{2, 0}, 0})->stagnation, 0);
  EXPECT_EQ(layer.history({{2, 0}, 0})->neighbours, 6);
  const bool with[] = {false, true, false};
  for (int k = 0; k < 3; ++k) {
    observe(with[k]);
    EXPECT_EQ(layer.history({{2, 0}, 0})->stagnation, k + 1) << k;
    EXPECT_EQ(layer.history({{2, 0}, 0})->neighbours, 6) << k;  // the most it ever had
  }
  EXPECT_EQ(state_at(layer, 2, 0), PatchState::explored);
}

TEST(ExplorationLayer, FallingEntropyAboveTheThresholdIsAnImprovement) {
  // A rough edge patch (sigma 0.2 m) whose variance halves at each observation keeps improving;
  // one whose variance stays put (a changed count only) stagnates.
  MlsMap map = terrain(0, 10, 0, 5, [](int x, int) {
    return std::vector<Patch>{x == 5 || x == 2 ? patch_with_variance(0, 0.04f) : surface_patch(0)};
  });
  ExplorationLayer layer = layer_for(map);
  float v = 0.04f;
  for (int k = 0; k < 4; ++k) {
    v *= 0.5f;
    layer.update(map, remeasure(map, {5, 0}, v));
    Patch same = patch_with_variance(0, 0.04f);
    same.count = static_cast<std::uint8_t>(11 + k);
    layer.update(map, mapping::apply_edits(map, {{{2, 0}, {same}}}));
  }
  EXPECT_EQ(layer.history({{5, 0}, 0})->stagnation, 0);
  EXPECT_EQ(state_at(layer, 5, 0), PatchState::frontier);
  EXPECT_EQ(layer.history({{2, 0}, 0})->stagnation, 4);
  EXPECT_EQ(state_at(layer, 2, 0), PatchState::explored);
}

TEST(ExplorationLayer, ClearedCellsAndCellsOfNewTilesFollowTheirDeltas) {
  MlsMap map = terrain(0, 10, 0, 10, [](int, int) { return std::vector<Patch>{surface_patch(0)}; });
  ExplorationLayer layer = layer_for(map);
  // Clearing a cell (and one that never held a patch, in a tile that does not exist) and
  // filling one in a new tile: the cleared cell's neighbours lose one neighbour.
  layer.update(map, mapping::apply_edits(
                        map, {{{5, 5}, {}}, {{40, 40}, {}}, {{-20, 3}, {surface_patch(0)}}}));
  EXPECT_FALSE(layer.state({{5, 5}, 0}).has_value());
  EXPECT_EQ(state_at(layer, 4, 4), PatchState::frontier);  // 7 neighbours now, next to explored
  EXPECT_EQ(state_at(layer, -20, 3), PatchState::unexplored);
  EXPECT_EQ(layer.size(), map.patch_count());
  ExplorationLayer full = layer;
  full.recompute(map);
  EXPECT_TRUE(full == layer);
}

TEST(ExplorationLayer, MergedPatchesKeepTheHistoryOfTheUpperOne) {
  // Cell (5, 0) holds patches at 0 and 0.6 m; an edit merges them into one vertical patch.
  MlsMap map = terrain(0, 10, 0, 5, [](int x, int) {
    std::vector<Patch> cell{surface_patch(0)};
    if (x == 5) cell.push_back(surface_patch(0.6f));
    return cell;
  });
  ExplorationLayer layer = layer_for(map);
  for (int k = 0; k < 2; ++k) {  // the upper patch stagnates twice
    Patch upper = surface_patch(0.6f);
    upper.variance = 9e-5f - 1e-5f * static_cast<float>(k);
    layer.update(map, mapping::apply_edits(map, {{{5, 0}, {surface_patch(0), upper}}}));
  }
  ASSERT_EQ(layer.history({{5, 0}, 1})->stagnation, 2);
  ASSERT_EQ(layer.history({{5, 0}, 0})->stagnation, 0);
  layer.update(map, mapping::apply_edits(map, {{{5, 0}, {wall_patch(0.0f, 0.6f)}}}));
  EXPECT_EQ(layer.history({{5, 0}, 0})->stagnation, 3);  // the upper's 2, plus this observation
  EXPECT_EQ(state_at(layer, 5, 0), PatchState::explored);
}

// Scans of the analytic room from a short walk, each inserted with its delta.
class ExplorationRoomScans : public ::testing::Test {
 protected:
  static std::vector<Eigen::Isometry3d> poses() {
    std::vector<Eigen::Isometry3d> out;
    const double xy[][2] = {{-2.0, 0.5}, {-1.0, -1.0}, {0.5, -0.3},
                            {0.6, -0.3}, {2.0, 0.4},   {2.0, 0.4}};
    for (const auto& p : xy) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = Eigen::Vector3d(p[0], p[1], 0.6);
      out.push_back(T);
    }
    return out;
  }
  static mapping::InsertStats scan(MlsMap& map, const Eigen::Isometry3d& T, std::uint64_t seed) {
    static const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
    static const data::AnalyticScene room = data::demo_room_scene();
    return mapping::insert_scan(map, data::simulate_scan(room, T, dirs, 30.0, 0.01, seed));
  }
};

TEST_F(ExplorationRoomScans, DeltaUpdatedLayerEqualsRecomputation) {
  MlsMap map;
  ExplorationLayer layer;
  std::uint64_t seed = 1;
  for (const auto& T : poses()) {
    const mapping::InsertStats st = scan(map, T, seed++);
    layer.update(map, st.delta);
    ASSERT_EQ(layer.revision(), map.revision());
    ExplorationLayer full = layer;
    full.recompute(map);
    ASSERT_TRUE(full == layer) << "after scan " << seed - 1;
  }
  EXPECT_EQ(layer.size(), map.patch_count());
  EXPECT_GT(layer.count(PatchState::explored), 10000u);
  EXPECT_GT(layer.count(PatchState::frontier), 100u);
  // Scanning twice from the same places stagnates patches that no scan can complete (the edges
  // of walls and of shadows): some are explored by that rule alone.
  std::size_t stagnated = 0;
  map.for_each_cell([&](CellIndex c, mapping::PatchRange r) {
    for (int i = 0; i < r.size(); ++i) {
      if (layer.history({c, i})->stagnation >= 3 && layer.state({c, i}) == PatchState::explored &&
          mapping::neighbour_count(map, {c, i}) < 8) {
        ++stagnated;
      }
    }
  });
  EXPECT_GT(stagnated, 0u);
}

TEST_F(ExplorationRoomScans, WithoutTheStagnationRuleTheStateIsAFunctionOfTheMap) {
  FrontierParams off;
  off.stagnation_observations = 0;
  MlsMap map;
  ExplorationLayer layer(off);
  std::uint64_t seed = 1;
  for (const auto& T : poses()) layer.update(map, scan(map, T, seed++).delta);
  ExplorationLayer fresh(off);
  fresh.update(map, mapping::full_delta(0, map.revision()));
  for (PatchState s : {PatchState::explored, PatchState::frontier, PatchState::unexplored}) {
    EXPECT_EQ(layer.count(s), fresh.count(s)) << to_string(s);
  }
  bool same = true;
  map.for_each_cell([&](CellIndex c, mapping::PatchRange r) {
    for (int i = 0; i < r.size(); ++i) same = same && layer.state({c, i}) == fresh.state({c, i});
  });
  EXPECT_TRUE(same);
}

TEST_F(ExplorationRoomScans, MissedOrFullDeltasRecomputeAndKeepTheHistories) {
  MlsMap map;
  ExplorationLayer layer;
  std::uint64_t seed = 1;
  for (const auto& T : poses()) layer.update(map, scan(map, T, seed++).delta);
  // A rebuilt map with the same patches (replace_map: a full delta) changes nothing.
  const ExplorationLayer before = layer;
  MlsMap copy = map;
  layer.update(map, mapping::replace_map(map, copy));
  EXPECT_EQ(layer.revision(), map.revision());
  EXPECT_TRUE(layer == before);
  // A missed scan: the next delta does not follow, so the layer recomputes; it then agrees with
  // its own recomputation, and the patches the missed scan changed were not observed by it.
  MlsMap other = map;
  ExplorationLayer skipping = layer;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(-3.0, 1.5, 0.6);
  scan(map, T, 50);  // not shown to the layer
  T.translation() = Eigen::Vector3d(-2.5, -1.5, 0.6);
  const mapping::InsertStats st = scan(map, T, 51);
  skipping.update(map, st.delta);
  EXPECT_EQ(skipping.revision(), map.revision());
  ExplorationLayer full = skipping;
  full.recompute(map);
  EXPECT_TRUE(full == skipping);
  EXPECT_EQ(skipping.size(), map.patch_count());
}

TEST(ExplorationLayer, RejectsBadParams) {
  FrontierParams p;
  p.stagnation_observations = -1;
  EXPECT_THROW(ExplorationLayer{p}, std::invalid_argument);
  p = {};
  p.min_frontier_cluster = 0;
  EXPECT_NE(validate(p).find("min_frontier_cluster"), std::string::npos);
  p = {};
  p.explored_entropy = NAN;
  EXPECT_FALSE(validate(p).empty());
}

}  // namespace
}  // namespace strata::exploration
