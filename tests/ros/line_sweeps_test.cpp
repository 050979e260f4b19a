// LaserScan lines of a tilting laser: where scans begin (the sweep rule), and a bag of simulated
// lines that reads back as the scans the robot's own ScanAssembler makes of the same lines.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <strata/data/parse_error.hpp>
#include <strata/data/scan_log.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/robot/scan_assembler.hpp>
#include <strata/robot/scan_pattern.hpp>
#include <strata/ros/bag_source.hpp>
#include <strata/ros/line_sweeps.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>

#include "build_map/build_map_run.hpp"
#include "ros/bag_writer.hpp"
#include "test_support.hpp"

namespace strata::ros {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

// The paper's pattern: a tilt sweep up at each of `pans` pan angles, `steps` lines a sweep.
std::vector<LineOrientation> pattern(int pans, int steps, double t0, double dt) {
  std::vector<LineOrientation> lines;
  for (int p = 0; p < pans; ++p) {
    for (int s = 0; s < steps; ++s) {
      const double t = t0 + dt * static_cast<double>(lines.size());
      lines.push_back({t, p * 2.0 * M_PI / pans, (-40.0 + 80.0 * s / (steps - 1)) * kDeg});
    }
  }
  return lines;
}

std::vector<LineOrientation> operator+(std::vector<LineOrientation> a,
                                       const std::vector<LineOrientation>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(LineSweeps, ThePapersPatternGivesOneScanPerFourSweepsWithOrWithoutAPause) {
  const auto one = pattern(4, 21, 0.0, 0.01);
  EXPECT_EQ(scan_starts(one, 1.0), (std::vector<std::size_t>{0}));
  // The next scan right after (no pause), and one after a pause.
  const auto three = one + pattern(4, 21, 0.84, 0.01) + pattern(4, 21, 5.0, 0.01);
  EXPECT_EQ(scan_starts(three, 1.0), (std::vector<std::size_t>{0, 84, 168}));
}

TEST(LineSweeps, ANoddingLaserGivesOneScanPerNodAndAPauseStartsOne) {
  std::vector<LineOrientation> lines;
  double t = 0.0;
  for (int nod = 0; nod < 3; ++nod) {
    for (int s = 0; s <= 20; ++s) lines.push_back({t += 0.01, 0.3, (-30.0 + 3.0 * s) * kDeg});
    for (int s = 19; s >= 1; --s) lines.push_back({t += 0.01, 0.3, (-30.0 + 3.0 * s) * kDeg});
  }
  // A scan begins with the first line that moves up again, after the bottom line of a nod.
  EXPECT_EQ(scan_starts(lines, 1.0), (std::vector<std::size_t>{0, 41, 81}));
  for (std::size_t k = 50; k < lines.size(); ++k) lines[k].stamp += 2.0;  // a pause mid-nod
  EXPECT_EQ(scan_starts(lines, 1.0), (std::vector<std::size_t>{0, 41, 50, 81}));
  // A laser that holds its tilt: lines make one scan until a pause.
  std::vector<LineOrientation> still(10, LineOrientation{0.0, 0.0, 0.1});
  for (std::size_t k = 0; k < still.size(); ++k) still[k].stamp = 0.1 * k + (k >= 6 ? 3.0 : 0.0);
  EXPECT_EQ(scan_starts(still, 1.0), (std::vector<std::size_t>{0, 6}));
  EXPECT_TRUE(scan_starts({}, 1.0).empty());
}

TEST(LineSweeps, PanAndTiltOfALaserPannedThenTilted) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const LineOrientation o = line_orientation(R, 3.0);
  EXPECT_NEAR(o.pan, 1.2, 1e-12);
  EXPECT_NEAR(o.tilt, 0.4, 1e-12);
}

// Three scans of the pioneer in indoor.sdf, simulated line by line: scan 1 follows scan 0
// without a pause, scan 2 after one.
struct SimulatedLines {
  std::vector<test::TestLine> lines;
  std::vector<std::pair<double, Eigen::Isometry3d>> odom;
  data::ScanLog log;  // the same lines assembled by robot::ScanAssembler
  robot::RobotModel model;
};

SimulatedLines simulated_lines() {
  const std::string src = STRATA_SOURCE_DIR;
  const sim::RayCaster world(sim::load_world(src + "/data/worlds/indoor.sdf"));
  SimulatedLines out{{}, {}, {}, robot::load_robot_model(src + "/data/robots/pioneer2at.urdf")};
  const robot::RobotModel& model = out.model;
  data::TiltScanPattern pattern;
  pattern.tilt_step = 4.0 * kDeg;
  const std::vector<robot::LineCommand> commands =
      robot::scan_lines(robot::scan_pattern_for(model.laser(), pattern), model);
  const double period = 1.0 / model.laser().update_rate;
  const double starts[] = {10.0, 10.0 + commands.size() * period, 20.0};
  // Off the grid: the beams of a laser at y = 0, yaw 0 fall on the cell boundary y = 0.
  const double places[][3] = {{0.013, 0.021, 0.1}, {-1.0, 0.5, 0.4}, {-2.5, 1.0, 1.3}};
  // With noise: noise-free returns of indoor.sdf's axis-aligned walls lie exactly on cell
  // boundaries, where float rounding decides the cell.
  sim::LidarParams lp;
  for (int k = 0; k < 3; ++k) {
    const sim::SimulatedRobot robot(world, model, places[k][0], places[k][1], places[k][2]);
    const Eigen::Isometry3d T = robot.true_pose_for_evaluation();
    const std::vector<float> ranges = sim::simulate_ranges(world, model, commands, T, lp);
    const std::size_t n = static_cast<std::size_t>(model.laser().samples);
    robot::ScanAssembler assembler(model);
    for (std::size_t j = 0; j < commands.size(); ++j) {
      test::TestLine l;
      l.stamp = starts[k] + static_cast<double>(j) * period;
      l.T_base_laser = model.T_base_laser(commands[j].pan, commands[j].tilt);
      l.ranges.assign(ranges.begin() + j * n, ranges.begin() + (j + 1) * n);
      assembler.add_line(commands[j], l.ranges);
      out.odom.emplace_back(l.stamp, T);
      out.lines.push_back(std::move(l));
    }
    data::add_scan(out.log, assembler.points(), starts[k], T, model.T_base_sensor());
  }
  out.log.sensor.min_range = model.laser().min_range;
  out.log.sensor.max_range = model.laser().max_range;
  out.log.sensor.range_sigma = model.laser().noise_stddev;
  out.log.sensor.base_height = -model.ground_z();
  return out;
}

TEST(LinesBag, LinesAssembleIntoTheScansOfTheRobotsAssemblerAndTheSameMap) {
  const fs::path dir = test::temp_dir("lines_bag");
  const SimulatedLines sim = simulated_lines();
  const std::string file = (dir / "lines.bag").string();
  const robot::LaserSpec& laser = sim.model.laser();
  test::LinesBagOptions lo;
  lo.angle_min = laser.min_angle;
  lo.angle_increment = (laser.max_angle - laser.min_angle) / (laser.samples - 1);
  lo.range_min = laser.min_range;
  lo.range_max = laser.max_range;
  test::write_lines_bag(file, sim.lines, sim.odom, sim.model.T_base_sensor(), lo);

  BagSourceOptions o;
  o.scan_topic = "/scan";
  o.sensor_frame = "scan_sensor";
  const auto source = open_rosbag(file, o);
  ASSERT_EQ(source->size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const data::SourceScan s = source->read(i);
    const data::Scan& want = sim.log.scans[i];
    EXPECT_NEAR(s.scan.stamp, want.stamp, 1e-6);
    EXPECT_TRUE(s.T_odom_base.isApprox(sim.log.odometry.poses[i].T_world_body(), 1e-9)) << i;
    EXPECT_TRUE(s.T_base_sensor.isApprox(sim.model.T_base_sensor(), 1e-9)) << i;
    ASSERT_EQ(s.scan.points.size(), want.points.size()) << i;
    double worst = 0.0;
    for (std::size_t k = 0; k < want.points.size(); ++k) {
      worst = std::max(worst, double((s.scan.points[k] - want.points[k]).norm()));
    }
    EXPECT_LT(worst, 1e-5) << i;
  }

  // build-map on the bag and on the log of the assembled scans: the same map. Each scan is
  // inserted at its odometry pose: registration and MCL would amplify the float rounding above
  // into millimetres (measured: 1.4 and 2.3 mm at scans 1 and 2); the cloud bag, bit-identical
  // to its log, is compared with both on.
  data::ScanLog log = sim.log;
  log.sensor.base_height.reset();  // MCL off in both runs, as in the bag's (no base_footprint)
  data::write_scan_log((dir / "log").string(), log);
  apps::BuildMapOptions b;
  b.progress = false;
  b.no_loops = true;
  b.no_register = true;
  b.source_dir = (dir / "log").string();
  b.out = (dir / "out_log").string();
  const apps::BuildMapResult from_log = apps::run_build_map(b);
  b.format = data::SourceFormat::rosbag;
  b.source_dir = file;
  b.out = (dir / "out_bag").string();
  b.rosbag.scan_topic = "scan";
  b.rosbag.sensor_frame = "scan_sensor";
  b.rosbag.sensor = {laser.min_range, laser.max_range, laser.noise_stddev};
  const apps::BuildMapResult from_bag = apps::run_build_map(b);
  EXPECT_EQ(from_bag.scans.size(), 3u);
  EXPECT_FALSE(from_bag.config.pipeline.use_mcl);
  EXPECT_EQ(from_bag.patches, from_log.patches);
  EXPECT_LT(test::largest_position_difference(from_bag.trajectory, from_log.trajectory), 1e-3);
  EXPECT_EQ(test::differing_patches((dir / "out_log" / "map.mls").string(),
                                    (dir / "out_bag" / "map.mls").string(), 1e-4f),
            0u);
  fs::remove_all(dir);
}

TEST(LinesBag, ALaserFrameTfNeverMentionsIsNamed) {
  const fs::path dir = test::temp_dir("lines_bag");
  const std::string file = (dir / "lines.bag").string();
  test::TestLine l;
  l.stamp = 1.0;
  l.ranges.assign(181, 2.0f);
  test::write_lines_bag(file, {l}, {{1.0, Eigen::Isometry3d::Identity()}},
                        Eigen::Isometry3d::Identity());
  BagSourceOptions o;
  o.scan_topic = "scan";
  o.sensor_frame = "tilt_mount";
  try {
    open_rosbag(file, o);
    FAIL() << "opened a bag without the sensor frame";
  } catch (const data::ParseError& e) {
    test::expect_one_line_with(e.what(), "lines.bag: frame 'tilt_mount' (--sensor-frame)");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace strata::ros
