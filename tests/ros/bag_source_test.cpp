// ROS bags as a scan source: a simulated scan log written into a bag (PointCloud2 + odometry +
// tf) reads back as the same scans and poses and builds the same map; bags that lack a topic, a
// frame or odometry, and files that are no bag, fail with one line naming what is missing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/scan_log.hpp>
#include <strata/data/trajectory.hpp>
#include <strata/ros/bag_source.hpp>

#include "build_map/build_map_run.hpp"
#include "robot/foyer_drive.hpp"
#include "ros/bag_writer.hpp"
#include "test_support.hpp"

namespace strata::ros {
namespace {

namespace fs = std::filesystem;

class BagSource : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("strata_test_bag_source_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    log_ = new data::ScanLog(test::foyer_drive_log());
    data::write_scan_log((*dir_ / "log").string(), *log_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete log_;
  }
  static std::string bag(const std::string& name, const test::CloudBagOptions& o = {}) {
    const std::string file = (*dir_ / (name + ".bag")).string();
    if (!fs::exists(file)) test::write_cloud_bag(*log_, file, o);
    return file;
  }
  static BagSourceOptions cloud_options(bool odometry = true) {
    BagSourceOptions o;
    o.cloud_topic = "cloud";
    if (odometry) o.odom_topic = "/odom";
    return o;
  }
  static std::string open_error(const std::string& file, const BagSourceOptions& o) {
    try {
      open_rosbag(file, o);
    } catch (const data::ParseError& e) {
      return e.what();
    }
    ADD_FAILURE() << "opened " << file;
    return {};
  }

  static fs::path* dir_;
  static data::ScanLog* log_;
};
fs::path* BagSource::dir_ = nullptr;
data::ScanLog* BagSource::log_ = nullptr;

void expect_same_scans(const data::ScanSource& source, const data::ScanLog& log) {
  ASSERT_EQ(source.size(), log.scans.size());
  EXPECT_EQ(source.info().format, data::SourceFormat::rosbag);
  ASSERT_TRUE(source.info().base_height.has_value());  // from base_footprint
  EXPECT_NEAR(*source.info().base_height, *log.sensor.base_height, 1e-12);
  for (std::size_t i = 0; i < source.size(); ++i) {
    const data::SourceScan s = source.read(i);
    EXPECT_NEAR(s.scan.stamp, log.scans[i].stamp, 1e-6);
    EXPECT_TRUE(s.T_odom_base.isApprox(log.odometry.poses[i].T_world_body(), 1e-9)) << i;
    EXPECT_TRUE(s.T_base_sensor.isApprox(log.T_base_sensor(i), 1e-9)) << i;
    ASSERT_EQ(s.scan.points.size(), log.scans[i].points.size()) << i;  // the NaN point is gone
    EXPECT_EQ(s.scan.points, log.scans[i].points) << i;
  }
}

TEST_F(BagSource, CloudsWithOdometryReadBackAsTheLogsScans) {
  const auto source = open_rosbag(bag("odom"), cloud_options());
  expect_same_scans(*source, *log_);
  EXPECT_EQ(source->name(0).rfind("/cloud@", 0), 0u) << source->name(0);
  EXPECT_THROW(source->read(source->size()), std::out_of_range);
}

TEST_F(BagSource, CloudsPosedByTfAloneAndOrganisedCloudsReadTheSame) {
  test::CloudBagOptions o;
  o.odometry = false;
  o.organised = true;
  expect_same_scans(*open_rosbag(bag("tf_only", o), cloud_options(false)), *log_);
}

TEST_F(BagSource, BuildMapOnTheBagGivesTheMapOfTheLog) {
  apps::BuildMapOptions o;
  o.progress = false;
  o.no_loops = true;  // quicker; registration and MCL run as on the log
  o.format = data::SourceFormat::scan_log;
  o.source_dir = (*dir_ / "log").string();
  o.out = (*dir_ / "out_log").string();
  const apps::BuildMapResult from_log = apps::run_build_map(o);
  o.format = data::SourceFormat::rosbag;
  o.source_dir = bag("odom");
  o.out = (*dir_ / "out_bag").string();
  o.rosbag.cloud_topic = "/cloud";
  o.rosbag.odom_topic = "odom";
  o.rosbag.sensor = {log_->sensor.min_range, log_->sensor.max_range, log_->sensor.range_sigma};
  const apps::BuildMapResult from_bag = apps::run_build_map(o);

  EXPECT_TRUE(from_bag.config.pipeline.use_mcl);
  EXPECT_EQ(from_bag.scans.size(), from_log.scans.size());
  EXPECT_EQ(from_bag.patches, from_log.patches);
  EXPECT_LT(test::largest_position_difference(from_bag.trajectory, from_log.trajectory), 1e-3);
  EXPECT_EQ(test::differing_patches((*dir_ / "out_log" / "map.mls").string(),
                                    (*dir_ / "out_bag" / "map.mls").string(), 1e-4f),
            0u);
}

TEST_F(BagSource, AMissingTopicIsNamedWithTheBagsTopicsOfThatType) {
  BagSourceOptions o = cloud_options();
  o.cloud_topic = "/velodyne_points";
  const std::string e = open_error(bag("odom"), o);
  test::expect_one_line_with(e, "odom.bag");
  test::expect_one_line_with(e, "'/velodyne_points' is not in the bag");
  test::expect_one_line_with(e, "sensor_msgs/PointCloud2 topics: /cloud)");
  o = cloud_options();
  o.odom_topic = "/wheel_odom";
  test::expect_one_line_with(open_error(bag("odom"), o), "nav_msgs/Odometry topics: /odom)");
}

TEST_F(BagSource, ATopicOfAnotherTypeIsNamedWithItsType) {
  BagSourceOptions o = cloud_options();
  o.cloud_topic = "/odom";
  const std::string e = open_error(bag("odom"), o);
  test::expect_one_line_with(e, "'/odom' holds nav_msgs/Odometry, not sensor_msgs/PointCloud2");
  o = cloud_options();
  o.scan_topic = o.cloud_topic;
  o.cloud_topic.clear();
  test::expect_one_line_with(open_error(bag("odom"), o),
                             "(the bag's sensor_msgs/LaserScan topics: none)");
}

TEST_F(BagSource, AFrameTfNeverMentionsIsNamed) {
  test::CloudBagOptions no_sensor;
  no_sensor.sensor_tf = false;
  const std::string e = open_error(bag("no_sensor_tf", no_sensor), cloud_options());
  test::expect_one_line_with(e,
                             "no_sensor_tf.bag: frame 'scan_sensor' (header.frame_id of /cloud)");
  test::expect_one_line_with(e,
                             "never in the bag's tf (its frames: base_footprint, base_link, odom)");
  BagSourceOptions o = cloud_options();
  o.base_frame = "chassis";
  test::expect_one_line_with(open_error(bag("odom"), o), "frame 'chassis' (the base frame)");
}

TEST_F(BagSource, NoOdometryIsAnError) {
  test::CloudBagOptions o;
  o.odometry = false;
  o.odom_tf = false;
  const std::string e = open_error(bag("no_odom", o), cloud_options(false));
  test::expect_one_line_with(e, "frame 'odom' (the odometry frame: without --odom-topic");
}

TEST_F(BagSource, AScanOutsideTheOdometrysSpanIsReportedByRead) {
  // The last cloud comes after the last odometry message: it cannot be posed, so read() names it
  // and the bag (build-map skips and counts it) while the others read.
  test::CloudBagOptions o;
  o.posed_scans = log_->scans.size() - 1;
  const std::string file = bag("late", o);
  const auto source = open_rosbag(file, cloud_options());
  ASSERT_EQ(source->size(), log_->scans.size());
  EXPECT_NO_THROW(source->read(0));
  try {
    source->read(source->size() - 1);
    FAIL() << "an unposed scan was read";
  } catch (const data::ParseError& e) {
    test::expect_one_line_with(
        e.what(), "late.bag: " + source->name(source->size() - 1) + ": no odometry at ");
  }
  // Posed by tf instead, the same scan fails on tf's extrapolation.
  try {
    open_rosbag(file, cloud_options(false))->read(source->size() - 1);
    FAIL() << "an unposed scan was read";
  } catch (const data::ParseError& e) {
    test::expect_one_line_with(e.what(), ": no tf odom <- base_link at ");
  }
}

TEST_F(BagSource, AFileThatIsNoBagAndAMissingFileAreNamed) {
  const std::string text = (*dir_ / "notes.bag").string();
  data::write_file_atomically(text, "this is not a bag\n");
  test::expect_one_line_with(open_error(text, cloud_options()),
                             "notes.bag: not a readable ROS bag");
  const std::string empty = (*dir_ / "empty.bag").string();
  data::write_file_atomically(empty, "");
  test::expect_one_line_with(open_error(empty, cloud_options()),
                             "empty.bag: not a readable ROS bag");
  test::expect_one_line_with(open_error((*dir_ / "none.bag").string(), cloud_options()),
                             "none.bag: no such file");
  test::expect_one_line_with(open_error(dir_->string(), cloud_options()), ": not a file");
}

TEST_F(BagSource, InvalidOptionsAreRefused) {
  BagSourceOptions o = cloud_options();
  o.scan_topic = "scan";
  EXPECT_THROW(open_rosbag(bag("odom"), o), std::invalid_argument);
  o = cloud_options();
  o.max_line_gap = 0.0;
  EXPECT_THROW(open_rosbag(bag("odom"), o), std::invalid_argument);
}

}  // namespace
}  // namespace strata::ros
