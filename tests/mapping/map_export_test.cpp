#include <gtest/gtest.h>

#include <strata/data/atomic_file.hpp>
#include <strata/mapping/colour_scale.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_stats.hpp>

#include "mapping/scenes.hpp"
#include "mapping/terrain.hpp"
#include "png_image.hpp"
#include "test_support.hpp"

namespace strata::mapping {
namespace {

MlsMap floor_and_wall() {
  MlsMap map;
  std::vector<Eigen::Vector3f> pts = test::flat(0.0f, 2.0f, 0.0f, 1.0f, 0.0f);
  test::append(pts, test::wall_x(2.05f, 0.0f, 1.0f, 0.0f, 2.0f));
  insert_scan(map, test::scan_from_world(pts, {0, 0, 1}));
  return map;
}

TEST(MapExport, PlyHoldsAQuadPerHorizontalAndABoxPerVerticalPatch) {
  const MlsMap map = floor_and_wall();
  const MapStats s = compute_stats(map);
  EXPECT_EQ(s.horizontal, 200u);
  EXPECT_EQ(s.vertical, 10u);
  const std::string path = (strata::test::temp_dir("ply") / "m.ply").string();
  export_ply(map, path);
  const std::string ply = data::read_file(path);
  const std::size_t vertices = 200 * 4 + 10 * 8, faces = 200 + 10 * 6;
  EXPECT_NE(ply.find("element vertex " + std::to_string(vertices) + "\n"), std::string::npos);
  EXPECT_NE(ply.find("element face " + std::to_string(faces) + "\n"), std::string::npos);
  const std::size_t header = ply.find("end_header\n") + 11;
  EXPECT_EQ(ply.size(), header + vertices * 15 + faces * 17);
}

TEST(MapExport, PngScalesTheMapByAWholeFactorToAtLeast800PixelsAndFramesIt) {
  const MlsMap map = floor_and_wall();  // cells x 0..20, y 0..9
  const std::string dir = strata::test::temp_dir("png").string();
  PngParams bare;
  bare.decorations = false;
  export_height_png(map, dir + "/bare.png", bare);
  const strata::test::RgbImage raster = strata::test::read_png(dir + "/bare.png");
  EXPECT_EQ(raster.width, 21 * 39);  // 39 = ceil(800 / 21) pixels per cell
  EXPECT_EQ(raster.height, 10 * 39);
  bare.min_long_side = 1;
  export_height_png(map, dir + "/cells.png", bare);
  EXPECT_EQ(strata::test::read_png(dir + "/cells.png").width, 21);

  export_height_png(map, dir + "/m.png");
  const strata::test::RgbImage picture = strata::test::read_png(dir + "/m.png");
  EXPECT_GT(picture.width, raster.width);    // the legend beside the map
  EXPECT_GT(picture.height, raster.height);  // title above, ticks and scale bar below
  // The decorated picture holds the bare raster unchanged: find the raster's first row in it.
  bool found = false;
  for (int y = 0; y + raster.height <= picture.height && !found; ++y) {
    for (int x = 0; x + raster.width <= picture.width && !found; ++x) {
      found = picture.at(x, y) == raster.at(0, 0) &&
              picture.at(x + raster.width - 1, y) == raster.at(raster.width - 1, 0) &&
              picture.at(x, y + raster.height - 1) == raster.at(0, raster.height - 1) &&
              picture.at(x + raster.width / 2, y + raster.height / 2) ==
                  raster.at(raster.width / 2, raster.height / 2);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_THROW(export_height_png(MlsMap{}, dir + "/e.png"), std::invalid_argument);
  PngParams bad;
  bad.min_long_side = 0;
  EXPECT_THROW(export_height_png(map, dir + "/b.png", bad), std::invalid_argument);
}

TEST(MapExport, HeightPngHasTheColourScaleTextAndVerticalPatchesDarker) {
  const MlsMap map = floor_and_wall();
  const MapStats s = compute_stats(map);
  const std::string path = (strata::test::temp_dir("png") / "m.png").string();
  export_height_png(map, path);
  const strata::test::RgbImage img = strata::test::read_png(path);
  // The legend's bar runs through the whole height scale, the map shows its ends.
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const Rgb c = height_colour(s.min.z() + f * (s.max.z() - s.min.z()), s.min.z(), s.max.z());
    EXPECT_GT(strata::test::count_colour(img, {c[0], c[1], c[2]}, 6), 20u) << "scale at " << f;
  }
  EXPECT_GT(strata::test::count_colour(img, {30, 30, 30}, 0), 2000u);  // labels, ticks, frame
  const Rgb wall = height_colour(s.max.z(), s.min.z(), s.max.z());
  EXPECT_GT(strata::test::count_colour(img, {wall[0] / 2, wall[1] / 2, wall[2] / 2}, 3),
            10u * 39 * 39 - 1);
}

TEST(MapExport, TraversabilityPngUsesViridisAndOutlinesThePathInWhite) {
  const MlsMap map = test::terrain(
      0, 30, 0, 20, [](int, int) { return std::vector<Patch>{test::surface_patch(0)}; });
  const TraversabilityMap layer = compute_traversability(map);
  const std::string path = (strata::test::temp_dir("png") / "t.png").string();
  PngParams bare;
  bare.decorations = false;
  std::vector<CellIndex> route;
  for (int x = 5; x < 25; ++x) route.push_back({x, 10});
  export_traversability_png(map, layer, path, route, bare);
  const strata::test::RgbImage img = strata::test::read_png(path);
  const int k = 27;  // ceil(800 / 30)
  ASSERT_EQ(img.width, 30 * k);
  auto centre = [&](int cx, int cy) { return img.at(cx * k + k / 2, (19 - cy) * k + k / 2); };
  const Rgb zero = viridis(0.0), one = viridis(1.0);
  EXPECT_EQ(centre(0, 0),
            (strata::test::Rgb{zero[0], zero[1], zero[2]}));  // the edge: no 8 neighbours
  EXPECT_EQ(centre(15, 5), (strata::test::Rgb{one[0], one[1], one[2]}));
  EXPECT_EQ(centre(15, 10), (strata::test::Rgb{255, 255, 255}));
  EXPECT_EQ(img.at(15 * k + k / 2, (19 - 10) * k - 1),
            (strata::test::Rgb{0, 0, 0}));  // outline above it
}

TEST(MapExport, ExplorationPngColoursEachStateAndDrawsTheRun) {
  const MlsMap map = test::terrain(
      0, 40, 0, 20, [](int, int) { return std::vector<Patch>{test::surface_patch(0)}; });
  // Explored west of x = 20, a frontier column at 20, unexplored east of it.
  const ExplorationStateFn state = [](PatchRef p) {
    return p.cell.x < 20    ? ExplorationState::explored
           : p.cell.x == 20 ? ExplorationState::frontier
                            : ExplorationState::unexplored;
  };
  const std::string dir = strata::test::temp_dir("png").string();
  PngParams bare;
  bare.decorations = false;
  export_exploration_png(map, state, dir + "/bare.png", {}, bare);
  const strata::test::RgbImage img = strata::test::read_png(dir + "/bare.png");
  const double total = static_cast<double>(img.width) * img.height;
  auto share = [&](ExplorationState s) {
    const Rgb c = exploration_colour(s);
    return static_cast<double>(strata::test::count_colour(img, {c[0], c[1], c[2]}, 0)) / total;
  };
  EXPECT_NEAR(share(ExplorationState::explored), 20.0 / 40, 1e-9);
  EXPECT_NEAR(share(ExplorationState::frontier), 1.0 / 40, 1e-9);
  EXPECT_NEAR(share(ExplorationState::unexplored), 19.0 / 40, 1e-9);

  ExplorationOverlay run;
  run.trajectory = {{0.5, 0.5, 0}, {3.5, 0.5, 0}, {3.5, 1.5, 0}};
  run.scan_positions = {{0.5, 0.5, 0}, {3.5, 1.5, 0}};
  run.viewpoints = {{3.5, 1.5, 0}};
  export_exploration_png(map, state, dir + "/run.png", run, bare);
  const strata::test::RgbImage drawn = strata::test::read_png(dir + "/run.png");
  const int k = 20;  // 800 / 40
  const strata::test::Rgb vermillion{213, 94, 0};
  EXPECT_EQ(drawn.at(static_cast<int>(2.0 / 0.1 * k), static_cast<int>((2.0 - 0.5) / 0.1 * k)),
            vermillion);
  EXPECT_EQ(drawn.at(static_cast<int>(3.5 / 0.1 * k), static_cast<int>((2.0 - 1.0) / 0.1 * k)),
            vermillion);
  EXPECT_EQ(drawn.at(static_cast<int>(0.5 / 0.1 * k), static_cast<int>((2.0 - 0.5) / 0.1 * k)),
            (strata::test::Rgb{255, 255, 255}));  // a scan: white dot
  export_exploration_png(map, state, dir + "/legend.png", run);
  EXPECT_GT(strata::test::read_png(dir + "/legend.png").width, drawn.width);
  EXPECT_THROW(export_exploration_png(map, {}, dir + "/x.png"), std::invalid_argument);
}

}  // namespace
}  // namespace strata::mapping
