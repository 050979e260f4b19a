#include <gtest/gtest.h>

#include <strata/data/atomic_file.hpp>
#include <strata/viewer/run_report.hpp>

#include "test_support.hpp"
#include "viewer/fixtures.hpp"

namespace strata::viewer {
namespace {

namespace fs = std::filesystem;

TEST(RunReport, HasTheViewThePlotsTheDecisionsAndThePoseGraph) {
  const fs::path dir = strata::test::temp_dir("report") / "explore1";
  test::RunFiles files;
  files.graph = true;
  test::write_run(dir, files);
  const std::string path = write_run_report(dir.string());
  EXPECT_EQ(path, (dir / "report.html").string());
  const std::string html = data::read_file(path);
  EXPECT_NE(html.find("<title>strata run: explore1</title>"), std::string::npos);
  EXPECT_NE(html.find("id=\"strata-view\""), std::string::npos);  // the 3D view
  EXPECT_NE(html.find("\"decisions\":[{"), std::string::npos);    // replayed
  EXPECT_NE(html.find("coverage over distance"), std::string::npos);
  EXPECT_NE(html.find("patches over scans"), std::string::npos);
  EXPECT_NE(html.find("<polyline"), std::string::npos);
  EXPECT_NE(html.find("<th>planner</th>"), std::string::npos);  // every column
  EXPECT_NE(html.find("<td>80.25</td>"), std::string::npos);    // as written
  EXPECT_NE(html.find("<iframe class=\"pose-graph\""), std::string::npos);
  EXPECT_NE(html.find("Pose-graph report"), std::string::npos);  // estimation's own page
  EXPECT_NE(html.find("APE"), std::string::npos);                // with the ground truth
}

TEST(RunReport, SaysWhatTheRunLacks) {
  const fs::path dir = strata::test::temp_dir("report") / "map_only";
  test::RunFiles none;
  none.decisions = none.paths = none.metrics = false;
  test::write_run(dir, none);
  const std::string html = data::read_file(write_run_report(dir.string()));
  EXPECT_NE(html.find("no metrics.csv"), std::string::npos);
  EXPECT_NE(html.find("no decisions.csv"), std::string::npos);
  EXPECT_NE(html.find("no graph.g2o"), std::string::npos);
  RunReportOptions options;
  options.pose_graph_html = "<html><body>the caller's report</body></html>";
  const std::string given = data::read_file(write_run_report(dir.string(), options));
  EXPECT_NE(given.find("the caller&#39;s report"), std::string::npos);
  EXPECT_THROW(write_run_report((dir / "missing").string()), std::runtime_error);
}

}  // namespace
}  // namespace strata::viewer
