// open_scan_log: the same scans and poses as read_scan_log, read one at a time, with bad input
// reported at open (pose files) or at read (scan files) naming the file.

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/scan_log.hpp>
#include <strata/data/scan_source.hpp>

#include "data/source_test_support.hpp"
#include "test_support.hpp"

namespace strata::data {
namespace {

namespace fs = std::filesystem;
using test_sources::contains;
using test_sources::error_of;
using test_sources::pose;

// Three scans, a sensor mount that changes at the third, ground truth, max_range unknown.
ScanLog small_log() {
  ScanLog log;
  log.sensor.range_sigma = 0.02;
  log.sensor.min_range = 0.1;
  log.sensor.max_range = 0.0;
  const Eigen::Isometry3d mount = pose(0.1, 0.0, 0.5), tilted = pose(0.1, 0.0, 0.5, 0.3, {0, 1, 0});
  add_scan(log, {{1, 2, 3}, {4, 5, 6}}, 0.5, pose(0, 0, 0), mount, pose(0.01, 0, 0));
  add_scan(log, {{1.0f / 3, 2, 3}}, 1.5, pose(1, 0, 0, 0.1), mount, pose(1.02, 0, 0, 0.11));
  add_scan(log, {{7, 8, 9}, {1, 1, 1}, {2, 2, 2}}, 2.5, pose(2, 1, 0, 0.2), tilted,
           pose(2.05, 1, 0, 0.2));
  return log;
}

class ScanLogSource : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("scanlog_source") / "log";
    write_scan_log(dir_.string(), small_log());
  }
  fs::path dir_;
};

TEST_F(ScanLogSource, ReadsWhatReadScanLogReadsBitForBit) {
  const ScanLog all = read_scan_log(dir_.string());
  const auto source = open_scan_log(dir_.string());
  ASSERT_EQ(source->size(), 3u);
  EXPECT_EQ(source->info().format, SourceFormat::scan_log);
  EXPECT_TRUE(source->info().has_ground_truth);
  EXPECT_EQ(source->info().sensor.min_range, 0.1);
  EXPECT_EQ(source->info().sensor.max_range, std::numeric_limits<double>::infinity());
  EXPECT_EQ(source->info().sensor.range_sigma, 0.02);
  for (std::size_t i = 0; i < source->size(); ++i) {
    const SourceScan s = source->read(i);
    EXPECT_EQ(s.index, i);
    EXPECT_EQ(s.name, source->name(i));
    EXPECT_EQ(s.scan.points, all.scans[i].points) << "scan " << i;
    EXPECT_EQ(s.scan.stamp, all.scans[i].stamp);
    EXPECT_EQ(s.scan.T_world_sensor.matrix(), all.scans[i].T_world_sensor.matrix());
    EXPECT_EQ(s.T_odom_base.matrix(), all.odometry.poses[i].T_world_body().matrix());
    EXPECT_EQ(s.T_base_sensor.matrix(), all.T_base_sensor(i).matrix());
    ASSERT_TRUE(s.T_world_base_true);
    EXPECT_EQ(s.T_world_base_true->matrix(), all.ground_truth->poses[i].T_world_body().matrix());
  }
  EXPECT_EQ(source->name(2), "000002.pcd");
  EXPECT_THROW(source->read(3), std::out_of_range);
  EXPECT_FALSE(source->info().base_height);  // small_log() does not record one
}

// base_height is optional: a log that records it gives it exactly (bit for bit through
// sensor.yaml), and a log written before the key existed still opens, without one.
TEST_F(ScanLogSource, BaseHeightRoundTripsAndOldLogsOpenWithout) {
  ScanLog log = small_log();
  log.sensor.base_height = 0.11 + 1.0 / 3.0 * 1e-9;
  write_scan_log(dir_.string(), log);
  EXPECT_EQ(read_scan_log(dir_.string()).sensor.base_height, log.sensor.base_height);
  const auto source = open_scan_log(dir_.string());
  ASSERT_TRUE(source->info().base_height);
  EXPECT_EQ(*source->info().base_height, *log.sensor.base_height);

  log.sensor.base_height.reset();
  write_scan_log(dir_.string(), log);
  EXPECT_EQ(read_file((dir_ / "sensor.yaml").string()).find("base_height"), std::string::npos);
  EXPECT_FALSE(read_scan_log(dir_.string()).sensor.base_height);
  EXPECT_FALSE(open_scan_log(dir_.string())->info().base_height);
}

// Localization lines (taken between scans, never inserted) round-trip through lines/ and
// lines.tum; a log without them has neither, and a rewrite without them removes them.
TEST_F(ScanLogSource, LocalizationLinesRoundTripAndGoAwayWhenRewrittenWithout) {
  ScanLog log = small_log();
  add_line(log, {{3, 0, 0.5f}, {0, 4, 0.5f}}, 0.9, pose(0.4, 0, 0, 0.05));
  add_line(log, {{5, 1, 0.5f}}, 1.2, pose(0.8, 0, 0, 0.08));
  write_scan_log(dir_.string(), log);
  const ScanLog back = read_scan_log(dir_.string());
  ASSERT_EQ(back.lines.size(), 2u);
  EXPECT_EQ(back.lines[1].points, log.lines[1].points);
  EXPECT_EQ(back.lines[1].stamp, 1.2);
  EXPECT_TRUE(back.lines[1].T_odom_base.isApprox(log.lines[1].T_odom_base, 1e-15));
  const auto source = open_scan_log(dir_.string());
  ASSERT_EQ(source->line_count(), 2u);
  const SourceScan l = source->read_line(0);
  EXPECT_EQ(l.name, "lines/000000.pcd");
  EXPECT_EQ(l.scan.points, log.lines[0].points);
  EXPECT_EQ(l.scan.stamp, 0.9);
  EXPECT_TRUE(l.T_base_sensor.isApprox(log.T_base_sensor(0), 0.0));
  EXPECT_THROW(source->read_line(2), std::out_of_range);

  write_scan_log(dir_.string(), small_log());
  EXPECT_FALSE(fs::exists(dir_ / "lines.tum"));
  EXPECT_TRUE(read_scan_log(dir_.string()).lines.empty());
  EXPECT_EQ(open_scan_log(dir_.string())->line_count(), 0u);
}

TEST_F(ScanLogSource, OpeningReadsNoScanAndReadNamesTheBadFile) {
  write_file_atomically((dir_ / "scans" / "000001.pcd").string(), "not a pcd\n");
  const auto source = open_scan_log(dir_.string());  // a corrupt scan does not stop the opening
  EXPECT_EQ(source->read(0).scan.points.size(), 2u);
  EXPECT_TRUE(contains(error_of([&] { source->read(1); }), "000001.pcd"));
  EXPECT_THROW(source->read(1), ParseError);
  fs::remove(dir_ / "scans" / "000002.pcd");
  const std::string missing = error_of([&] { source->read(2); });
  EXPECT_TRUE(contains(missing, "000002.pcd: missing scan"));
  EXPECT_EQ(missing.find('\n'), std::string::npos);
}

TEST_F(ScanLogSource, TooFewOdometryPosesNameFileAndLine) {
  write_file_atomically((dir_ / "odometry.tum").string(),
                        "# stamp tx ty tz qx qy qz qw\n0.5 0 0 0 0 0 0 1\n1.5 1 0 0 0 0 0 1\n");
  const std::string e = error_of([&] { open_scan_log(dir_.string()); });
  EXPECT_TRUE(contains(e, "odometry.tum:3: ends after 2 poses, but 3 are needed"));
}

TEST_F(ScanLogSource, UnparsableOdometryLineNamesFileAndLine) {
  write_file_atomically((dir_ / "odometry.tum").string(),
                        "0.5 0 0 0 0 0 0 1\n1.5 1 0 zero 0 0 0 1\n2.5 0 0 0 0 0 0 1\n");
  EXPECT_TRUE(contains(error_of([&] { open_scan_log(dir_.string()); }), "odometry.tum:2:"));
}

TEST_F(ScanLogSource, FolderWithoutScansOrLogIsNamed) {
  for (int i = 0; i < 3; ++i) fs::remove(dir_ / "scans" / ("00000" + std::to_string(i) + ".pcd"));
  EXPECT_TRUE(contains(error_of([&] { open_scan_log(dir_.string()); }),
                       (dir_ / "scans").string() + ": no PCD files, but sensor.yaml lists 3"));
  fs::remove_all(dir_ / "scans");
  EXPECT_TRUE(contains(error_of([&] { open_scan_log(dir_.string()); }),
                       (dir_ / "scans").string() + ": no such folder"));
  const fs::path empty = dir_.parent_path() / "empty";
  fs::create_directories(empty);
  EXPECT_TRUE(contains(error_of([&] { open_scan_log(empty.string()); }), "sensor.yaml"));
  EXPECT_THROW(open_scan_log((dir_.parent_path() / "nowhere").string()), ParseError);
}

}  // namespace
}  // namespace strata::data
