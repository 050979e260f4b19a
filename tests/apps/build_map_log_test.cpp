// build-map on a simulated scan log: a corrupt scan is named, skipped and counted, the run goes
// on; the output folder of an earlier run is refused without --force.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/data/scan_log.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/mapping/map_file.hpp>

#include "build_map/build_map_run.hpp"
#include "robot/foyer_drive.hpp"
#include "test_support.hpp"

namespace strata::apps {
namespace {

namespace fs = std::filesystem;

// The foyer drive (robot/foyer_drive.hpp) written as a scan log in `dir`.
std::string simulated_log(const fs::path& dir) {
  const std::string log = (dir / "log").string();
  data::write_scan_log(log, test::foyer_drive_log());
  return log;
}

BuildMapOptions options(const std::string& log, const fs::path& out) {
  BuildMapOptions o;
  o.format = data::SourceFormat::scan_log;
  o.source_dir = log;
  o.out = out.string();
  o.progress = false;
  return o;
}

class BuildMapLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs the tests of this suite in parallel processes, each
    // with its own SetUpTestSuite, which must not clear another's log.
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("strata_test_build_map_log_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    log_ = new std::string(simulated_log(*dir_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete log_;
  }
  static fs::path* dir_;
  static std::string* log_;
};
fs::path* BuildMapLog::dir_ = nullptr;
std::string* BuildMapLog::log_ = nullptr;

TEST_F(BuildMapLog, CorruptScanIsNamedSkippedAndCountedAndTheRunGoesOn) {
  const fs::path log = *dir_ / "corrupt";
  fs::copy(*log_, log, fs::copy_options::recursive);
  const std::size_t n = data::read_scan_log(log.string()).scans.size();
  ASSERT_GE(n, 6u);
  data::write_file_atomically((log / "scans" / "000003.pcd").string(),
                              "VERSION .7\nFIELDS x y\ngarbage\n");
  const fs::path out = *dir_ / "out_corrupt";
  const BuildMapResult r = run_build_map(options(log.string(), out));
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_EQ(r.skipped[0].index, 3u);
  EXPECT_EQ(r.scans.size(), n - 1);
  EXPECT_TRUE(r.config.pipeline.use_mcl);  // the log records base_height
  EXPECT_EQ(r.config.pipeline.base_height, *data::read_scan_log(log_->c_str()).sensor.base_height);

  const nlohmann::json s = nlohmann::json::parse(data::read_file((out / "summary.json").string()));
  EXPECT_EQ(s["scans"], n - 1);
  EXPECT_EQ(s["scans_skipped"], 1);
  EXPECT_EQ(s["skipped"][0]["index"], 3);
  EXPECT_EQ(s["skipped"][0]["file"], "000003.pcd");
  const std::string reason = s["skipped"][0]["reason"];
  EXPECT_NE(reason.find((log / "scans" / "000003.pcd").string()), std::string::npos) << reason;
  EXPECT_EQ(s["interrupted"], false);
  EXPECT_EQ(s["registered"], r.counts.registered);
  EXPECT_EQ(s["turned_registrations"], r.counts.turned_registrations);
  EXPECT_EQ(s["held_registrations"], r.counts.held_registrations);
  EXPECT_EQ(s["options"]["mcl"], true);
  // A short drive in a room: the estimate stays within a few centimetres of the truth.
  EXPECT_LT(s["ground_truth"]["ape_rmse_m"].get<double>(), 0.05) << s["ground_truth"].dump();
  EXPECT_EQ(s["outputs"].size(), 8u);

  // Every output is there and loads; the trajectory has one pose per scan taken, in order.
  const data::Trajectory t = data::read_tum((out / "trajectory.tum").string());
  ASSERT_EQ(t.poses.size(), n - 1);
  const data::ScanLog all = data::read_scan_log(log_->c_str());
  EXPECT_EQ(t.poses[3].stamp, all.odometry.poses[4].stamp);  // scan 3 is missing
  EXPECT_EQ(mapping::load_map((out / "map.mls").string()).patch_count(), s["patches"]);
  for (const char* name :
       {"map.ply", "map_height.png", "map_traversability.png", "graph.g2o", "report.html"}) {
    EXPECT_GT(fs::file_size(out / name), 100u) << name;
  }
  EXPECT_FALSE(fs::exists(out / ".scratch"));
}

TEST_F(BuildMapLog, AFolderHoldingARunIsRefusedWithoutForce) {
  const fs::path out = *dir_ / "out_twice";
  BuildMapOptions o = options(*log_, out);
  o.no_register = true;  // quick
  run_build_map(o);
  const auto before = fs::last_write_time(out / "summary.json");
  try {
    run_build_map(o);
    FAIL() << "a second run into the same folder must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already holds a run (map.mls"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), before);
  // A temporary file a killed write left behind goes, and --force replaces the run.
  data::write_file_atomically((out / ".map.ply.tmp123").string(), "half");
  o.force = true;
  const BuildMapResult r = run_build_map(o);
  EXPECT_FALSE(fs::exists(out / ".map.ply.tmp123"));
  EXPECT_EQ(r.counts.registered, 0u);
  EXPECT_EQ(nlohmann::json::parse(
                data::read_file((out / "summary.json").string()))["options"]["register"],
            false);
}

}  // namespace
}  // namespace strata::apps
