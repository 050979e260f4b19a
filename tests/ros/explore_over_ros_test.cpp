// The whole system over ROS: strata_sim_node as the robot, strata_explore_node exploring it, on a
// master of the test's own. The run must end by itself with the map published, and cover what
// the direct run (the same loop on the simulator in-process) covers, within a small margin.
#include <gtest/gtest.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <topic_tools/shape_shifter.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <mutex>
#include <nlohmann/json.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/exploration/coverage.hpp>
#include <strata/exploration/explorer.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>
#include <thread>
#include <unordered_map>

#include "explore/explore_run.hpp"
#include "robot/robot_fixtures.hpp"
#include "robot/sim_worlds.hpp"
#include "ros/node_process.hpp"
#include "ros/ros_environment.hpp"
#include "test_support.hpp"

namespace strata::ros {
namespace {

const auto* const kEnvironment = test::RosEnvironment::instance();

/// Explored patch tops of a published map cloud, by cell.
class PublishedMap {
 public:
  PublishedMap(const sensor_msgs::PointCloud2& cloud, double resolution)
      : grid_(params(resolution)) {
    int x = -1, y = -1, z = -1, state = -1;
    for (const auto& f : cloud.fields) {
      const int o = static_cast<int>(f.offset);
      if (f.name == "x") x = o;
      if (f.name == "y") y = o;
      if (f.name == "z") z = o;
      if (f.name == "state") state = o;
    }
    EXPECT_TRUE(x >= 0 && y >= 0 && z >= 0 && state >= 0) << "map cloud lacks x, y, z or state";
    for (std::size_t i = 0; i + cloud.point_step <= cloud.data.size(); i += cloud.point_step) {
      auto at = [&](int o) {
        float v;
        std::memcpy(&v, &cloud.data[i + o], 4);
        return v;
      };
      ++patches_;
      if (at(state) != 1.0f) continue;  // explored only
      const mapping::CellIndex c = grid_.cell_at(at(x), at(y));
      tops_[key(c)].push_back(at(z));
    }
  }
  bool explored(const Eigen::Vector3d& p, double tolerance) const {
    const auto it = tops_.find(key(grid_.cell_at(p.x(), p.y())));
    if (it == tops_.end()) return false;
    for (const float z : it->second) {
      if (std::abs(z - p.z()) <= tolerance) return true;
    }
    return false;
  }
  std::size_t patches() const { return patches_; }

 private:
  static mapping::MlsParams params(double resolution) {
    mapping::MlsParams p;
    p.resolution = resolution;
    return p;
  }
  static std::int64_t key(mapping::CellIndex c) {
    return (static_cast<std::int64_t>(c.x) << 32) ^ static_cast<std::uint32_t>(c.y);
  }
  mapping::MlsMap grid_;  // only for its cell geometry
  std::unordered_map<std::int64_t, std::vector<float>> tops_;
  std::size_t patches_ = 0;
};

TEST(ExploreOverRos, TwoRoomsEndByThemselvesAndCoverWhatTheDirectRunCovers) {
  const auto dir = strata::test::temp_dir("explore_over_ros");
  const std::string world =
      strata::test::write_world(dir, "two_rooms.sdf", strata::test::two_rooms_models());
  const std::string urdf_path = strata::test::pioneer_urdf();
  const robot::RobotModel model = robot::load_robot_model(urdf_path);
  const double start_x = -1.0, start_y = 0.0;

  // The direct run: the loop on the simulator in this process, as `strata explore` runs it.
  apps::ExploreOptions options;
  options.world = world;
  options.robot = urdf_path;
  const apps::config::StackConfig config = apps::explore_config(options, model);
  exploration::ExplorerParams params;
  params.exploration = config.exploration;
  params.loop = config.loop;
  params.planner = config.planner;
  params.pipeline = config.pipeline;
  const sim::RayCaster caster(sim::load_world(world));
  sim::SimulatedRobot direct_robot(caster, model, start_x, start_y, 0.0, config.sim.robot);
  exploration::CoverageParams cp;
  cp.traversability = config.planner.traversability;
  cp.cost = config.planner.cost;
  const exploration::CoverageReference reference(
      sim::ground_truth_map(caster),
      direct_robot.true_pose_for_evaluation() * Eigen::Vector3d(0, 0, model.ground_z()), cp);
  const Eigen::Isometry3d T_map_world = direct_robot.T_world_odom_for_evaluation().inverse();
  exploration::Explorer direct(direct_robot, params);
  const exploration::ExplorationResult dr = direct.run();
  ASSERT_EQ(dr.terminated_reason, "no candidates") << dr.detail;
  const double direct_coverage =
      reference.coverage(direct.pipeline().map(), direct.layer(), T_map_world);

  // The same over ROS. 10 times real time and the simulator's 0.5 s command timeout: a command
  // that arrives late on a loaded machine runs on for at most 0.5 s of robot time (at 20 times
  // with a 2 s timeout a starved controller overshot its turns and the run ended "stuck").
  ::ros::NodeHandle nh;
  nh.setParam("/use_sim_time", true);
  nh.setParam("/robot_description", data::read_file(urdf_path));
  const std::string out = (dir / "ros_out").string();
  std::mutex mutex;
  sensor_msgs::PointCloud2 last_map;
  int maps = 0;
  const ::ros::Subscriber sub =
      nh.subscribe<sensor_msgs::PointCloud2>("/explore/map", 2, [&](const auto& m) {
        std::lock_guard<std::mutex> lock(mutex);
        last_map = *m;
        ++maps;
      });
  // Everything else the node publishes, counted.
  std::atomic<int> markers{0}, frontiers{0}, candidates{0}, viewpoints{0}, paths{0};
  std::vector<::ros::Subscriber> others;
  for (const auto& [topic, n] :
       std::vector<std::pair<std::string, std::atomic<int>*>>{{"/explore/map_markers", &markers},
                                                              {"/explore/frontiers", &frontiers},
                                                              {"/explore/candidates", &candidates},
                                                              {"/explore/viewpoint", &viewpoints},
                                                              {"/explore/path", &paths}}) {
    std::atomic<int>* counter = n;
    others.push_back(nh.subscribe<topic_tools::ShapeShifter>(
        topic, 2, [counter](const topic_tools::ShapeShifter::ConstPtr&) { ++*counter; }));
  }
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);
  ::ros::AsyncSpinner spinner(1);
  spinner.start();
  test::NodeProcess sim(STRATA_SIM_NODE,
                        {"__name:=sim", "_world:=" + world, "_start_x:=" + std::to_string(start_x),
                         "_start_y:=" + std::to_string(start_y), "_real_time_factor:=10"},
                        dir / "sim.log");
  test::NodeProcess explore(
      STRATA_EXPLORE_NODE,
      {"__name:=explore", "_out:=" + out, "_force:=true", "_events_topic:=/sim/events"},
      dir / "explore.log");
  // Pause once the first map is out: no scan while paused, the map saved on request, then on.
  const auto wall_until = [](int seconds) {
    return std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  };
  for (const auto until = wall_until(120); std::chrono::steady_clock::now() < until;) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (maps > 0) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std_srvs::Trigger pause, save, resume;
  ASSERT_TRUE(::ros::service::waitForService("/explore/pause", 10000));
  ASSERT_TRUE(::ros::service::call("/explore/pause", pause)) << explore.log();
  EXPECT_TRUE(pause.response.success) << pause.response.message;
  // The answer came once the loop stood at its safe point: from here on nothing is scanned.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a map in flight arrives
  int maps_paused;
  {
    std::lock_guard<std::mutex> lock(mutex);
    maps_paused = maps;
  }
  ASSERT_TRUE(::ros::service::call("/explore/save_map", save));
  EXPECT_TRUE(save.response.success) << save.response.message;
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/map.mls")) << save.response.message;
  std::this_thread::sleep_for(std::chrono::seconds(2));
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(maps, maps_paused) << "scans were taken while paused";
  }
  ASSERT_TRUE(::ros::service::call("/explore/resume", resume));
  EXPECT_TRUE(resume.response.success) << resume.response.message;

  const std::optional<int> code = explore.wait_exit(std::chrono::minutes(5));
  ASSERT_TRUE(code.has_value()) << "the exploration over ROS did not end within 5 minutes\n"
                                << explore.log();
  EXPECT_EQ(*code, 0) << explore.log() << "\n--- sim ---\n" << sim.log();

  const nlohmann::json summary = nlohmann::json::parse(data::read_file(out + "/summary.json"));
  EXPECT_EQ(summary["terminated_reason"], "no candidates") << summary.dump(2);
  EXPECT_EQ(summary["falls"], 0);
  EXPECT_EQ(summary["collisions"], 0);
  EXPECT_GE(summary["viewpoints"].get<int>(), 1);
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/map.mls"));

  // The map was published after every scan, and the last one is the final map; the boxes, the
  // frontiers, the candidates, the viewpoint, the path and map -> odom came too.
  EXPECT_GE(markers, 1);
  EXPECT_GE(frontiers, 1);
  EXPECT_GE(candidates, 1);
  EXPECT_GE(viewpoints, 1);
  EXPECT_GE(paths, 1);
  EXPECT_TRUE(tf_buffer._frameExists("map") && tf_buffer._frameExists("odom"))
      << tf_buffer.allFramesAsString();
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GE(maps, summary["scans"].get<int>());
  const PublishedMap published(last_map, config.pipeline.map.resolution);
  EXPECT_EQ(published.patches(), summary["patches"].get<std::size_t>());
  const double ros_coverage = reference.coverage(
      [&](const Eigen::Vector3d& p, double tol) { return published.explored(p, tol); },
      T_map_world);
  std::printf("coverage over ROS %.3f (%zu patches), direct %.3f\n", ros_coverage,
              published.patches(), direct_coverage);
  EXPECT_GE(ros_coverage, 0.9);
  EXPECT_NEAR(ros_coverage, direct_coverage, 0.05)
      << "over ROS " << ros_coverage << ", direct " << direct_coverage;
}

TEST(ExploreOverRos, CtrlCWritesWhatWasExploredAndExitsNonZero) {
  const auto dir = strata::test::temp_dir("explore_over_ros_sigint");
  const std::string world =
      strata::test::write_world(dir, "two_rooms.sdf", strata::test::two_rooms_models());
  ::ros::NodeHandle nh("/sigint");
  nh.setParam("/use_sim_time", true);
  nh.setParam("robot_description", data::read_file(strata::test::pioneer_urdf()));
  std::atomic<int> maps{0};
  const ::ros::Subscriber sub = nh.subscribe<sensor_msgs::PointCloud2>(
      "/sigint/explore/map", 2, [&](const auto&) { ++maps; });
  ::ros::AsyncSpinner spinner(1);
  spinner.start();
  const std::string out = (dir / "out").string();
  test::NodeProcess sim(STRATA_SIM_NODE,
                        {"__ns:=/sigint", "__name:=sim", "_world:=" + world, "_start_x:=-1.0",
                         "_real_time_factor:=10"},
                        dir / "sim.log");
  test::NodeProcess explore(
      STRATA_EXPLORE_NODE,
      {"__ns:=/sigint", "__name:=explore", "_out:=" + out, "_events_topic:=/sigint/sim/events"},
      dir / "explore.log");
  for (const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
       maps == 0 && std::chrono::steady_clock::now() < until;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GT(maps, 0) << explore.log();
  const int code = explore.stop();  // SIGINT, as Ctrl-C
  EXPECT_EQ(code, 1) << explore.log();
  const nlohmann::json summary = nlohmann::json::parse(data::read_file(out + "/summary.json"));
  EXPECT_EQ(summary["terminated_reason"], "interrupted") << summary.dump(2);
  EXPECT_GE(summary["scans"].get<int>(), 1);
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/map.mls"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/trajectory.tum"));
}

TEST(ExploreOverRos, AssembledCloudsExploreTwoRoomsToTheEnd) {
  // The robot sweeps by itself whenever it stands and publishes PointCloud2s (scan_mode cloud on
  // both sides): every scan is the first cloud after the robot came to rest.
  const auto dir = strata::test::temp_dir("explore_over_ros_cloud");
  const std::string world =
      strata::test::write_world(dir, "two_rooms.sdf", strata::test::two_rooms_models());
  ::ros::NodeHandle nh("/cloud_mode");
  nh.setParam("/use_sim_time", true);
  nh.setParam("robot_description", data::read_file(strata::test::pioneer_urdf()));
  const std::string out = (dir / "out").string();
  test::NodeProcess sim(STRATA_SIM_NODE,
                        {"__ns:=/cloud_mode", "__name:=sim", "_world:=" + world, "_start_x:=-1.0",
                         "_real_time_factor:=10", "_scan_mode:=cloud"},
                        dir / "sim.log");
  test::NodeProcess explore(STRATA_EXPLORE_NODE,
                            {"__ns:=/cloud_mode", "__name:=explore", "_out:=" + out,
                             "_scan_mode:=cloud", "_events_topic:=/cloud_mode/sim/events"},
                            dir / "explore.log");
  const std::optional<int> code = explore.wait_exit(std::chrono::minutes(3));
  ASSERT_TRUE(code.has_value()) << explore.log();
  EXPECT_EQ(*code, 0) << explore.log() << "\n--- sim ---\n" << sim.log();
  const nlohmann::json summary = nlohmann::json::parse(data::read_file(out + "/summary.json"));
  EXPECT_EQ(summary["terminated_reason"], "no candidates") << summary.dump(2);
  EXPECT_EQ(summary["falls"], 0);
  EXPECT_EQ(summary["collisions"], 0);
  EXPECT_GT(summary["distance_m"].get<double>(), 3.0);  // through the door into the east room
}

TEST(ExploreOverRos, AMissingRobotDescriptionIsOneLineAndNoHang) {
  const auto dir = strata::test::temp_dir("explore_no_urdf");
  test::NodeProcess explore(STRATA_EXPLORE_NODE, {"__ns:=/lonely", "__name:=explore"},
                            dir / "explore.log");
  const std::optional<int> code = explore.wait_exit(std::chrono::seconds(30));
  ASSERT_TRUE(code.has_value()) << "the node hung without robot_description";
  EXPECT_NE(*code, 0);
  const std::string log = explore.log();
  EXPECT_NE(log.find("/lonely/robot_description"), std::string::npos) << log;
}

}  // namespace
}  // namespace strata::ros
