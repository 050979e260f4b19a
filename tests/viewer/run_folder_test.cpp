#include <gtest/gtest.h>

#include <filesystem>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/viewer/run_folder.hpp>

#include "test_support.hpp"
#include "viewer/fixtures.hpp"

namespace strata::viewer {
namespace {

namespace fs = std::filesystem;

/// The message of what `f` throws, or "" when it throws nothing.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

TEST(RunFolder, ReadsEveryFileOfARun) {
  const fs::path dir = strata::test::temp_dir("run") / "run1";
  test::write_run(dir);
  const RunData run = read_run(dir.string());
  EXPECT_EQ(run.map.patch_count(), 10000u);
  ASSERT_TRUE(run.trajectory && run.ground_truth && run.metrics && run.decisions_table);
  EXPECT_EQ(run.trajectory->poses.size(), 3u);
  ASSERT_EQ(run.decisions.size(), 2u);
  EXPECT_EQ(run.decisions[1].scan, 1);
  EXPECT_EQ(run.decisions[1].viewpoint, Eigen::Vector3d(8, 3, 0));
  EXPECT_DOUBLE_EQ(run.decisions[0].utility, 0.93);
  EXPECT_EQ(run.decisions[0].candidates, 50);
  EXPECT_EQ(run.decisions_table->columns.back(), "planner");  // extra columns are kept
  ASSERT_EQ(run.paths.size(), 2u);
  EXPECT_EQ(run.paths[0].waypoints.size(), 3u);
  EXPECT_EQ(run.metrics->rows.size(), 3u);
}

TEST(RunFolder, OptionalFilesMayBeMissingButNotTheMap) {
  const fs::path dir = strata::test::temp_dir("run") / "bare";
  test::RunFiles none;
  none.trajectory = none.ground_truth = none.decisions = none.paths = none.metrics = false;
  test::write_run(dir, none);
  const RunData run = read_run(dir.string());
  EXPECT_FALSE(run.trajectory);
  EXPECT_TRUE(run.decisions.empty());
  fs::remove(dir / "map.mls");
  const std::string e = error_of([&] { read_run(dir.string()); });
  EXPECT_NE(e.find(dir.string()), std::string::npos) << e;
  EXPECT_NE(e.find("map.mls"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { read_run((dir / "nowhere").string()); }).find("nowhere"),
            std::string::npos);
}

TEST(RunFolder, MalformedFilesAreNamedWithTheLine) {
  const fs::path dir = strata::test::temp_dir("run") / "bad";
  test::write_run(dir);
  const std::string decisions = (dir / "decisions.csv").string();
  data::write_file_atomically(decisions,
                              "decision,scan,x,y,z,gain,cost,utility,candidates,seconds\n"
                              "0,0,1,2,3,4,5,6,7,8\n0,x,1,2,3,4,5,6,7,8\n");
  std::string e = error_of([&] { read_run(dir.string()); });
  EXPECT_NE(e.find("decisions.csv:3"), std::string::npos) << e;
  data::write_file_atomically(decisions, "decision,scan,x\n0,0,1\n");
  e = error_of([&] { read_run(dir.string()); });
  EXPECT_NE(e.find("no column 'y'"), std::string::npos) << e;
  data::write_file_atomically(decisions,
                              "decision,scan,x,y,z,gain,cost,utility,candidates,seconds\n0,0,1\n");
  e = error_of([&] { read_run(dir.string()); });
  EXPECT_NE(e.find("decisions.csv:2: 3 cells"), std::string::npos) << e;
  fs::remove(decisions);
  data::write_file_atomically((dir / "paths.json").string(),
                              R"({"paths":[{"decision":0,"waypoints":[[1,2]]}]})");
  e = error_of([&] { read_run(dir.string()); });
  EXPECT_NE(e.find("paths.json"), std::string::npos) << e;
  EXPECT_NE(e.find("paths[0]"), std::string::npos) << e;
  data::write_file_atomically((dir / "paths.json").string(), "{not json");
  EXPECT_THROW(read_run(dir.string()), data::ParseError);
}

TEST(CsvTable, QuotedCellsAndBlankLines) {
  const std::string path = (strata::test::temp_dir("csv") / "t.csv").string();
  data::write_file_atomically(path, "a, b ,c\n\n1,\"x, \"\"y\"\"\",3\r\n");
  const CsvTable t = read_csv(path);
  ASSERT_EQ(t.columns.size(), 3u);
  EXPECT_EQ(t.columns[1], "b");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][1], "x, \"y\"");
  EXPECT_EQ(t.lines[0], 3u);
  EXPECT_DOUBLE_EQ(t.number(0, "c"), 3.0);
  EXPECT_THROW(t.number(0, "b"), std::invalid_argument);
}

}  // namespace
}  // namespace strata::viewer
