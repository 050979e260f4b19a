#include <gtest/gtest.h>

#include <map>
#include <strata/exploration/information_gain.hpp>
#include <strata/exploration/scan_rays.hpp>
#include <strata/mapping/patch_math.hpp>
#include <strata/mapping/raycast.hpp>

#include "exploration/exploration_fixtures.hpp"
#include "mapping/terrain.hpp"

namespace strata::exploration {
namespace {

using mapping::MlsMap;
using mapping::Patch;
using mapping::test::surface_patch;
using mapping::test::terrain;
using mapping::test::wall_patch;

// A corridor 2 m wide (cells x 0..19) and 8 m long (y 0..79), walls 2.5 m high on the west,
// south and east; open to the north, where nothing is known.
MlsMap corridor() {
  return terrain(-1, 21, -1, 80, [](int x, int y) {
    if (x < 0 || x > 19 || y < 0) return std::vector<Patch>{wall_patch(0.0f, 2.5f)};
    return std::vector<Patch>{surface_patch(0.0f)};
  });
}

mapping::PatchRef floor_at(const MlsMap& map, double x, double y) { return {map.cell_at(x, y), 0}; }

TEST(ScanRays, ThePaperPatternHas58644RaysFromTheLaser) {
  const ScanRays rays = scan_rays(test::pioneer());
  EXPECT_EQ(rays.size(), 58644u);
  EXPECT_EQ(rays.origin.size(), rays.size());
  EXPECT_NEAR(rays.direction[1234].norm(), 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(rays.max_range, test::pioneer().laser().max_range);
  // The origins lie at the laser, about sensor_height above the ground.
  const double h = sensor_height(test::pioneer());
  EXPECT_GT(h, 0.2);
  EXPECT_NEAR(rays.origin[0].z() - test::pioneer().ground_z(), h, 0.1);
}

TEST(ScanRays, StandingPoseSitsOnThePatchTiltedByItsPlane) {
  // A ramp rising along +x at 10 degrees: the base is pitched by 10 degrees (nose up) and its
  // ground contact lies on the patch top.
  const MlsMap ramp = terrain(0, 40, 0, 20, [](int x, int) {
    return std::vector<Patch>{surface_patch(mapping::test::ramp_height(x, 0, 10.0))};
  });
  const mapping::PatchRef ref{{20, 10}, 0};
  const auto T = standing_pose(ramp, ref, 0.0, test::pioneer());
  ASSERT_TRUE(T);
  const Eigen::Vector3d up = T->linear().col(2);
  EXPECT_NEAR(std::acos(up.z()), 10.0 * M_PI / 180, 1e-3);
  EXPECT_LT(up.x(), 0.0);  // the normal leans back on an upward ramp
  const Eigen::Vector3d contact = *T * Eigen::Vector3d(0, 0, test::pioneer().ground_z());
  EXPECT_NEAR(contact.z(), ramp.patches(ref.cell)[0].mean, 1e-6);
  EXPECT_NEAR(contact.x(), 2.05, 1e-6);
  EXPECT_FALSE(standing_pose(ramp, {{100, 100}, 0}, 0.0, test::pioneer()));
}

// The reference: every ray in order, mapping::raycast, a Kalman update of the hit patch's
// scratch variance and H(before) - H(after) (paper eqs. 2 and 3), plus the unknown cells the ray
// enters within the height band (raycast() with its range cut where the ray leaves the band).
GainResult reference_gain(const MlsMap& map, const ScanRays& rays, const Eigen::Isometry3d& T,
                          const GainParams& gp, std::size_t& patches) {
  std::map<std::pair<std::uint64_t, int>, double> scratch;
  GainResult g;
  const double ground = (T * Eigen::Vector3d(0, 0, rays.ground_z)).z();
  mapping::RaycastParams rp;
  rp.max_range = rays.max_range;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector3d o = T * rays.origin[i].cast<double>();
    const Eigen::Vector3d d = T.linear() * rays.direction[i].cast<double>();
    const mapping::RaycastResult r = mapping::raycast(map, o, d, rp);
    if (r.hit && r.hit->distance < rays.min_range) continue;
    double band_range = rays.max_range;
    if (d.z() > 1e-12)
      band_range = std::min(band_range, (ground + gp.unknown_band - o.z()) / d.z());
    if (d.z() < -1e-12)
      band_range = std::min(band_range, (ground - gp.unknown_band - o.z()) / d.z());
    if (band_range > 0.0) {
      mapping::RaycastParams band = rp;
      band.max_range = band_range;
      g.unknown_cells += mapping::raycast(map, o, d, band).unknown_cells;
    }
    if (!r.hit) continue;
    ++g.hits;
    const Patch& p = map.patches(r.hit->cell)[r.hit->patch];
    const auto key =
        std::make_pair(mapping::tile_key({r.hit->cell.x, r.hit->cell.y}), r.hit->patch);
    auto [it, inserted] = scratch.try_emplace(key, static_cast<double>(p.variance));
    const double var_m = static_cast<float>(gp.noise.variance(r.hit->distance));
    const double after = mapping::kalman_update(p.mean, it->second, p.mean, var_m).variance;
    g.patch_gain += mapping::patch_entropy(it->second) - mapping::patch_entropy(after);
    it->second = after;
  }
  patches = scratch.size();
  g.unknown_gain = gp.unknown_cell_gain * static_cast<double>(g.unknown_cells);
  return g;
}

TEST(InformationGain, EqualsRayByRayKalmanUpdatesOfScratchVariances) {
  const MlsMap map = corridor();
  const auto T = standing_pose(map, floor_at(map, 1.0, 4.0), 0.3, test::pioneer());
  ASSERT_TRUE(T);
  const mapping::RaycastGrid grid(map);
  for (const double band : {2.0, 1e9}) {  // the default, and DESIGN.md's literal rule
    GainParams gp;
    gp.unknown_cell_gain = 0.07;
    gp.unknown_band = band;
    GainEvaluator eval(scan_rays(test::pioneer()), gp);
    const GainResult g = eval.evaluate(grid, *T);
    std::size_t patches = 0;
    const GainResult want = reference_gain(map, eval.rays(), *T, gp, patches);
    EXPECT_EQ(g.rays, 58644u);
    EXPECT_EQ(g.hits, want.hits);
    EXPECT_EQ(g.patches, patches);
    EXPECT_EQ(g.unknown_cells, want.unknown_cells) << "band " << band;
    EXPECT_NEAR(g.patch_gain, want.patch_gain, 1e-6 * want.patch_gain);
    EXPECT_NEAR(g.unknown_gain, want.unknown_gain, 1e-9);
    EXPECT_NEAR(g.gain, g.patch_gain + g.unknown_gain, 1e-9);
    EXPECT_GT(g.unknown_cells, 1000u);
    EXPECT_GT(g.patch_gain, 0.0);
    // Buffers are reused: the same answer twice.
    EXPECT_EQ(eval.evaluate(grid, *T).gain, g.gain);
  }
}

TEST(InformationGain, ViewpointFacingUnknownSpaceGainsMoreThanOneFacingAMappedWall) {
  // At the corridor's closed south end the robot sees walls and known floor and the unknown
  // only through the far opening; at its open north end half of its view is unknown.
  const MlsMap map = corridor();
  GainEvaluator eval(scan_rays(test::pioneer()));
  const mapping::RaycastGrid grid(map);
  const auto south = standing_pose(map, floor_at(map, 1.0, 0.5), M_PI / 2, test::pioneer());
  const auto north = standing_pose(map, floor_at(map, 1.0, 7.5), M_PI / 2, test::pioneer());
  ASSERT_TRUE(south && north);
  const GainResult gs = eval.evaluate(grid, *south);
  const GainResult gn = eval.evaluate(grid, *north);
  EXPECT_GT(gn.gain, 1.5 * gs.gain) << "north " << gn.gain << ", south " << gs.gain;
  EXPECT_GT(gn.unknown_cells, gs.unknown_cells);
}

// A big explored room (10 x 10 m, walls 2.5 m, no ceiling) beside a small one (2 x 2 m) whose
// east wall has a 1 m door onto unknown space.
MlsMap two_rooms() {
  return terrain(-1, 122, -1, 101, [](int x, int y) {
    const bool big = x >= 0 && x <= 99 && y >= 0 && y <= 99;
    const bool small = x >= 101 && x <= 120 && y >= 40 && y <= 59;
    const bool big_wall = x >= -1 && x <= 100 && y >= -1 && y <= 100 && !big;
    const bool small_wall = x >= 100 && x <= 121 && y >= 39 && y <= 60 && !small;
    const bool door = x == 121 && y >= 45 && y <= 54;
    if (big || small) return std::vector<Patch>{surface_patch(0.0f)};
    if ((big_wall || small_wall) && !door) return std::vector<Patch>{wall_patch(0.0f, 2.5f)};
    return std::vector<Patch>{};
  });
}

TEST(InformationGain, AnExploredRoomWithoutCeilingGainsLessThanADoorOntoUnknownSpace) {
  const MlsMap map = two_rooms();
  const mapping::RaycastGrid grid(map);
  const auto centre = standing_pose(map, floor_at(map, 5.0, 5.0), 0.0, test::pioneer());
  const auto door = standing_pose(map, floor_at(map, 11.5, 5.0), 0.0, test::pioneer());
  ASSERT_TRUE(centre && door);
  GainEvaluator eval(scan_rays(test::pioneer()));
  const GainResult gc = eval.evaluate(grid, *centre), gd = eval.evaluate(grid, *door);
  EXPECT_EQ(gc.unknown_cells, 0u);  // within 2 m of the floor everything around is known
  EXPECT_GT(gd.unknown_cells, 100000u);
  EXPECT_GT(gd.gain, 10.0 * gc.gain) << "door " << gd.gain << ", centre " << gc.gain;

  // DESIGN.md's literal rule (every unknown cell crossed, however high) also counts, for the
  // rays that clear the walls, every cell beyond them up to 30 m: the explored room then gains
  // some 50 times what re-measuring it is worth, about half the door's gain.
  GainParams literal;
  literal.unknown_band = INFINITY;
  GainEvaluator all(scan_rays(test::pioneer()), literal);
  const GainResult lc = all.evaluate(grid, *centre), ld = all.evaluate(grid, *door);
  EXPECT_GT(lc.unknown_cells, 1000000u);
  EXPECT_GT(lc.gain, 20.0 * gc.gain);
  EXPECT_GT(ld.gain, lc.gain);
  EXPECT_GT(lc.gain, 0.3 * ld.gain);
}

TEST(InformationGain, AClosedKnownRoomGivesOnlyPatchGain) {
  // In the scanned closed room (ceiling included) no ray crosses an unknown cell; the gain is
  // what re-measuring the patches brings, and a patch measured more is worth less.
  const auto& room = test::closed_room();
  GainEvaluator eval(scan_rays(test::pioneer()));
  const mapping::RaycastGrid grid(room.map);
  const auto level =
      mapping::closest_level(room.map.patches(room.map.cell_at(0.25, 0.25)), 0.0f, 0.3f);
  ASSERT_TRUE(level);
  const auto T =
      standing_pose(room.map, {room.map.cell_at(0.25, 0.25), *level}, 0.0, test::pioneer());
  ASSERT_TRUE(T);
  const GainResult g = eval.evaluate(grid, *T);
  EXPECT_LT(g.unknown_cells, g.rays / 1000);  // at most a few gaps between the patches
  EXPECT_GT(g.hits, g.rays * 99 / 100);
  EXPECT_GT(g.patch_gain, 0.0);

  MlsMap sharper =
      terrain(0, 10, 0, 10, [](int, int) { return std::vector<Patch>{surface_patch(0.0f)}; });
  MlsMap vaguer = terrain(0, 10, 0, 10, [](int, int) {
    Patch p = surface_patch(0.0f);
    p.variance = 4e-4f;
    return std::vector<Patch>{p};
  });
  const auto Ts = standing_pose(sharper, {{5, 5}, 0}, 0.0, test::pioneer());
  const auto Tv = standing_pose(vaguer, {{5, 5}, 0}, 0.0, test::pioneer());
  const double gs = eval.evaluate(mapping::RaycastGrid(sharper), *Ts).patch_gain;
  const double gv = eval.evaluate(mapping::RaycastGrid(vaguer), *Tv).patch_gain;
  EXPECT_GT(gv, gs);
}

TEST(InformationGain, ASurfaceWhoseTopIsUnknownGainsFromAboveOnly) {
  // A deck 1.2 m over the road (x >= 2 m), level with the ground west of it. Where only its
  // underside is known (seen from the road), a scan from the ground beside it sees its top for
  // the first time: its patches gain as from a prior 0.5 m wide, several times what
  // re-measuring a known top gains. A scan from the road under it gains the same either way.
  const auto site = [](bool top_unknown) {
    return terrain(0, 60, 0, 60, [=](int x, int) {
      if (x < 20) return std::vector<Patch>{surface_patch(1.2f)};
      Patch deck = surface_patch(1.2f);
      deck.set_top_seen_from_below(top_unknown);
      return std::vector<Patch>{surface_patch(0.0f), deck};
    });
  };
  const MlsMap unknown_top = site(true), known_top = site(false);
  const mapping::RaycastGrid grid_unknown(unknown_top), grid_known(known_top);
  GainEvaluator eval(scan_rays(test::pioneer()));
  const auto above = standing_pose(known_top, {{15, 30}, 0}, 0.0, test::pioneer());
  const auto below = standing_pose(known_top, {{40, 30}, 0}, 0.0, test::pioneer());
  ASSERT_TRUE(above && below);
  const GainResult au = eval.evaluate(grid_unknown, *above), ak = eval.evaluate(grid_known, *above);
  EXPECT_EQ(au.unknown_cells, ak.unknown_cells);
  EXPECT_GT(au.patch_gain, 2.0 * ak.patch_gain) << au.patch_gain << " vs " << ak.patch_gain;
  const GainResult bu = eval.evaluate(grid_unknown, *below), bk = eval.evaluate(grid_known, *below);
  EXPECT_EQ(bu.unknown_cells, bk.unknown_cells);
  EXPECT_DOUBLE_EQ(bu.gain, bk.gain);
}

TEST(InformationGain, RejectsBadInput) {
  GainParams p;
  p.unknown_cell_gain = -1.0;
  EXPECT_THROW(GainEvaluator(scan_rays(test::pioneer()), p), std::invalid_argument);
  EXPECT_THROW(GainEvaluator(ScanRays{}), std::invalid_argument);
  ScanRays long_ray = scan_rays(test::pioneer());
  long_ray.direction[7] *= 2.0f;  // the rays are cast as unit directions
  EXPECT_THROW(GainEvaluator{long_ray}, std::invalid_argument);
  const MlsMap map = corridor();
  mapping::RaycastParams no_unknown;
  no_unknown.count_unknown = false;
  GainEvaluator eval(scan_rays(test::pioneer()));
  EXPECT_THROW(eval.evaluate(mapping::RaycastGrid(map, no_unknown), Eigen::Isometry3d::Identity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace strata::exploration
