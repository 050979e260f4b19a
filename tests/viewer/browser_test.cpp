// The 3D view in a real browser: headless Chromium opens the pages from disk. Each test fails on
// any console message and checks what the screenshot shows. Skipped without Chromium.

#include "viewer/browser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <strata/data/atomic_file.hpp>
#include <strata/mapping/colour_scale.hpp>
#include <strata/viewer/run_report.hpp>
#include <strata/viewer/view_page.hpp>

#include "png_image.hpp"
#include "test_support.hpp"
#include "viewer/fixtures.hpp"

namespace strata::viewer {
namespace {

using strata::test::count_colour;
using strata::test::RgbImage;

constexpr strata::test::Rgb kBackground{238, 240, 243};  // the page's #eef0f3
constexpr const char* kTopView = "#view=top&projection=orthographic&hud=0";

strata::test::Rgb rgb(mapping::Rgb c) { return {c[0], c[1], c[2]}; }

class Browser : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto found = test::find_chromium();
    if (!found) {
      GTEST_SKIP() << "no chromium on the PATH (Debian's chromium: scripts/install_deps.sh; or set "
                      "STRATA_CHROMIUM)";
    }
    chromium_ = *found;
  }

  std::string chromium_;
};

/// The page ran, drew, and nothing reached the console.
void expect_clean(const test::PageRun& r) {
  EXPECT_EQ(r.exit_code, 0) << r.screenshot;
  for (const std::string& line : r.console) ADD_FAILURE() << r.screenshot << ": console: " << line;
  EXPECT_EQ(r.attribute("data-console-errors"), "0") << r.attribute("data-console-error-first");
  EXPECT_FALSE(r.attribute("data-first-frame-ms").empty())
      << r.screenshot << ": the page never drew";
}

std::size_t not_background(const RgbImage& img) {
  return static_cast<std::size_t>(img.width) * img.height - count_colour(img, kBackground, 6);
}

TEST_F(Browser, MapViewShowsTheMapsColoursInTheirProportionsAndSwitchesThem) {
  const auto dir = strata::test::temp_dir("browser");
  const mapping::MlsMap map = test::two_levels();  // west half 0 m, east half 1 m
  const mapping::TraversabilityMap t = mapping::compute_traversability(map);
  const std::string page = (dir / "two_levels.html").string();
  ViewContent content;
  content.map = &map;
  content.traversability = &t;
  content.title = "two levels";
  write_view(page, content);
  const std::vector<test::PageRun> runs = test::open_pages(
      chromium_,
      {{page + kTopView + "&colour=height", (dir / "height.png").string()},
       {page + kTopView + "&colour=traversability", (dir / "traversability.png").string()}});
  for (const test::PageRun& r : runs) expect_clean(r);
  const RgbImage height = strata::test::read_png(runs[0].screenshot);
  const RgbImage trav = strata::test::read_png(runs[1].screenshot);
  EXPECT_EQ(runs[0].attribute("data-colouring"), "height");
  EXPECT_EQ(runs[1].attribute("data-colouring"), "traversability");

  // From above, each level covers half of the map: the two ends of the height scale.
  const double map_px = static_cast<double>(not_background(height));
  EXPECT_GT(map_px, 0.3 * height.width * height.height) << "the map is not drawn";
  const double low = count_colour(height, rgb(mapping::height_colour(0, 0, 1)), 10) / map_px;
  const double high = count_colour(height, rgb(mapping::height_colour(1, 0, 1)), 10) / map_px;
  EXPECT_NEAR(low, 0.5, 0.03);
  EXPECT_NEAR(high, 0.5, 0.03);

  // Traversability: the share of patches at 0 (the edges, the step) and at 1 (the rest).
  std::size_t zero = 0, free = 0;
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange) {
    const float v = *t.value({c, 0});
    zero += v < 0.05f;
    free += v > 0.98f;
  });
  const double cells = static_cast<double>(map.patch_count());
  ASSERT_GT(zero, 0u);
  EXPECT_NEAR(count_colour(trav, rgb(mapping::viridis(0)), 40) / map_px, zero / cells, 0.03);
  EXPECT_NEAR(count_colour(trav, rgb(mapping::viridis(1)), 10) / map_px, free / cells, 0.03);

  // Switching the colouring changed most of the map.
  std::size_t changed = 0;
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x)
      changed += strata::test::colour_distance(height.at(x, y), trav.at(x, y)) > 30;
  }
  EXPECT_GT(static_cast<double>(changed) / map_px, 0.4);

  // The panels (hidden in these pictures): the legend, the scale bar and the grid.
  for (const char* text : {"height of the patch top", "grid resolution 0.1 m",
                           " m (at the view centre)", "two levels"})
    EXPECT_NE(runs[0].dom.find(text), std::string::npos) << text;
  EXPECT_NE(runs[1].dom.find("traversability t (0 = not traversable)"), std::string::npos);
}

/// Centroid of the pixels of colour c (within tol), and their count.
std::pair<Eigen::Vector2d, std::size_t> centroid(const RgbImage& img, const strata::test::Rgb& c,
                                                 int tol) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (strata::test::colour_distance(img.at(x, y), c) <= tol) {
        sum += Eigen::Vector2d(x + 0.5, y + 0.5);
        ++n;
      }
    }
  }
  return {n ? Eigen::Vector2d(sum / static_cast<double>(n)) : sum, n};
}

TEST_F(Browser, ReplaySliderMovesTheRobotDecisionByDecision) {
  const auto dir = strata::test::temp_dir("browser");
  test::write_run(dir / "run");
  const RunData run = read_run((dir / "run").string());
  ViewContent content;
  content.map = &run.map;
  content.run = &run;
  const std::string page = (dir / "run.html").string();
  write_view(page, content);
  const std::vector<test::PageRun> runs =
      test::open_pages(chromium_, {{page + kTopView + "&step=0", (dir / "step0.png").string()},
                                   {page + kTopView + "&step=1", (dir / "step1.png").string()}});
  for (const test::PageRun& r : runs) expect_clean(r);
  EXPECT_EQ(runs[0].attribute("data-step"), "0");
  EXPECT_EQ(runs[1].attribute("data-step"), "1");
  // Decision 0 comes after scan 0, decision 1 after scan 1.
  EXPECT_EQ(runs[0].attribute("data-robot"), "2.000,2.000,0.000");
  EXPECT_EQ(runs[1].attribute("data-robot"), "5.000,5.000,0.000");

  // The 10 x 10 m floor fills a square of the picture; the robot (magenta) stands where its
  // pose is in it, at both steps.
  const std::vector<Eigen::Vector3d> poses = test::fixture_poses();
  for (int step = 0; step < 2; ++step) {
    const RgbImage img = strata::test::read_png(runs[static_cast<std::size_t>(step)].screenshot);
    int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        if (strata::test::colour_distance(img.at(x, y), kBackground) <= 6) continue;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
    const double ppm = (x1 - x0 + 1) / 10.0;
    EXPECT_NEAR((y1 - y0 + 1) / 10.0, ppm, 0.02 * ppm) << "the floor is not square";
    const auto [at, n] = centroid(img, rgb(mapping::Rgb{255, 0, 255}), 12);
    ASSERT_GT(n, 30u) << "no robot at step " << step;
    const Eigen::Vector3d& p = poses[static_cast<std::size_t>(step)];
    EXPECT_NEAR(at.x(), x0 + p.x() * ppm, 4.0) << "step " << step;
    EXPECT_NEAR(at.y(), y1 + 1 - p.y() * ppm, 4.0) << "step " << step;
  }
}

TEST_F(Browser, RunReportOpensWithItsViewPlotsAndPoseGraph) {
  const auto dir = strata::test::temp_dir("browser") / "run";
  test::RunFiles files;
  files.graph = true;
  test::write_run(dir, files);
  const std::string report = write_run_report(dir.string());
  const test::PageRun r =
      test::open_page(chromium_, report, (dir.parent_path() / "report.png").string(), 1000, 1400);
  expect_clean(r);
  for (const char* text :
       {"<h2>Progress</h2>", "<h2>Decisions</h2>", "<h2>Pose graph</h2>", "<polyline"})
    EXPECT_NE(r.dom.find(text), std::string::npos) << text;
  // The pose-graph report's frame took the height of its page.
  const std::size_t frame = r.dom.find("<iframe class=\"pose-graph\"");
  ASSERT_NE(frame, std::string::npos);
  EXPECT_NE(r.dom.substr(frame, r.dom.find('>', frame) - frame).find("style=\"height:"),
            std::string::npos);
  EXPECT_GT(not_background(strata::test::read_png(r.screenshot)), 1000u);
}

TEST_F(Browser, ABigMapShowsItsCoarseLevelFirstThenTheDetail) {
  const auto dir = strata::test::temp_dir("browser");
  const mapping::MlsMap map = test::flat_map(
      200, 100, [](int x, int y) { return 0.03f * static_cast<float>((x * 7 + y * 3) % 11); });
  ViewContent content;
  content.map = &map;
  ViewParams params;
  params.coarse_above = 1000;  // as if it were big
  params.coarse_budget = 500;
  const std::string page = (dir / "big.html").string();
  write_view(page, content, params);
  const test::PageRun r = test::open_page(chromium_, page, (dir / "big.png").string());
  expect_clean(r);
  EXPECT_EQ(r.attribute("data-first-frame-level"), "coarse");
  EXPECT_EQ(r.attribute("data-level"), "detail");  // switched once the first frame was out
  EXPECT_GT(not_background(strata::test::read_png(r.screenshot)), 640u * 480u / 5);
}

TEST_F(Browser, TheHarnessSeesConsoleErrors) {
  const auto dir = strata::test::temp_dir("browser");
  const std::string page = (dir / "broken.html").string();
  data::write_file_atomically(page,
                              "<!DOCTYPE html><html><body><script>console.error('planted');"
                              "undefinedFunction();</script></body></html>");
  const test::PageRun r = test::open_page(chromium_, page, (dir / "broken.png").string(), 200, 100);
  ASSERT_EQ(r.console.size(), 2u);
  EXPECT_NE(r.console[0].find("planted"), std::string::npos);
  EXPECT_NE(r.console[1].find("undefinedFunction"), std::string::npos);
}

}  // namespace
}  // namespace strata::viewer
