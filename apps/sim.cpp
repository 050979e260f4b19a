// strata sim scan | drive | truth: the simulator from the command line.

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <strata/data/pcd_io.hpp>
#include <strata/data/scan_log.hpp>
#include <strata/mapping/map_file.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/scan_drive.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "parse_position.hpp"

namespace strata::apps {
namespace {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

Pose2 parse_pose(const std::string& text) {
  const std::vector<double> v = parse_numbers(text, "--at");
  if (v.size() != 3)
    throw std::invalid_argument("--at expects x,y,yaw (metres, radians), got '" + text + "'");
  return {v[0], v[1], v[2]};
}

std::vector<Eigen::Vector2d> parse_path(const std::string& text) {
  std::vector<Eigen::Vector2d> path;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ';');) {
    if (item.find_first_not_of(' ') == std::string::npos) continue;
    const std::vector<double> v = parse_numbers(item, "--path");
    if (v.size() != 2)
      throw std::invalid_argument("--path expects \"x,y;x,y;...\", got '" + item + "'");
    path.emplace_back(v[0], v[1]);
  }
  if (path.empty()) throw std::invalid_argument("--path has no waypoints");
  return path;
}

struct SimOptions {
  std::string world, robot, at = "0,0,0", out, path, log;
  double scan_every = 2.0;
  double resolution = mapping::MlsParams{}.resolution;
  int samples = sim::GroundTruthParams{}.samples_per_side;
  std::uint64_t seed = 1;
  bool no_noise = false;
};

sim::SimRobotParams robot_params(const SimOptions& o) {
  sim::SimRobotParams p;
  p.seed = o.seed;
  p.lidar.seed = o.seed;
  p.lidar.noise = !o.no_noise;
  if (o.no_noise) p.odometry = {0.0, 0.0, 0.0};
  return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_scan(const SimOptions& o) {
  const sim::RayCaster world(sim::load_world(o.world));
  const Pose2 at = parse_pose(o.at);
  sim::SimulatedRobot robot(world, robot::load_robot_model(o.robot), at.x, at.y, at.yaw,
                            robot_params(o));
  const auto t0 = std::chrono::steady_clock::now();
  const robot::RobotScan s = robot.take_scan({});
  const double dt = seconds_since(t0);
  // Points in the sensor frame; the VIEWPOINT is the sensor's true pose in the world.
  const Eigen::Isometry3d T_world_sensor = robot.true_pose_for_evaluation() * s.T_base_sensor;
  data::write_pcd(o.out, s.scan.points, data::PcdEncoding::binary, T_world_sensor);
  const Eigen::Vector3d p = robot.true_pose_for_evaluation().translation();
  std::printf("robot at (%.3f, %.3f, %.3f) m, yaw %.3f rad\n", p.x(), p.y(), p.z(), at.yaw);
  std::printf("points: %zu (sensor frame, VIEWPOINT = T_world_sensor)\n", s.scan.points.size());
  std::printf("simulated in %.4f s\nwrote %s\n", dt, o.out.c_str());
}

void run_drive(const SimOptions& o) {
  const sim::RayCaster world(sim::load_world(o.world));
  const Pose2 at = parse_pose(o.at);
  sim::SimulatedRobot robot(world, robot::load_robot_model(o.robot), at.x, at.y, at.yaw,
                            robot_params(o));
  // The path is given in world coordinates; the robot drives in its odometry frame, which
  // starts at the start pose.
  const Eigen::Isometry3d T_odom_world = robot.T_world_odom_for_evaluation().inverse();
  std::vector<Eigen::Vector2d> path_odom;
  for (const Eigen::Vector2d& w : parse_path(o.path)) {
    path_odom.push_back((T_odom_world * Eigen::Vector3d(w.x(), w.y(), 0.0)).head<2>());
  }
  sim::ScanDriveParams dp;
  dp.scan_every = o.scan_every;
  const auto t0 = std::chrono::steady_clock::now();
  const sim::ScanDriveResult r = sim::drive_and_scan(robot, path_odom, dp);
  data::write_scan_log(o.log, r.log);
  std::printf("waypoints reached: %zu of %zu, driven %.3f m (odometry) in %.1f s robot time\n",
              r.waypoints_reached, path_odom.size(), r.distance, robot.time());
  std::printf("stop: %s%s%s\n", robot::to_string(r.stop.reason), r.stop.detail.empty() ? "" : ": ",
              r.stop.detail.c_str());
  const Eigen::Vector3d e = robot.true_pose_for_evaluation().translation() -
                            robot.T_world_odom_for_evaluation() * robot.odometry().translation();
  std::printf("odometry error at the end: %.3f m\n", e.head<2>().norm());
  std::printf("scans: %zu, simulated in %.2f s\nwrote %s\n", r.log.scans.size(), seconds_since(t0),
              o.log.c_str());
}

void run_truth(const SimOptions& o) {
  const sim::RayCaster world(sim::load_world(o.world));
  sim::GroundTruthParams p;
  p.map.resolution = o.resolution;
  p.samples_per_side = o.samples;
  const auto t0 = std::chrono::steady_clock::now();
  mapping::MlsMap map = sim::ground_truth_map(world, p);
  const double dt = seconds_since(t0);
  map.shrink_to_fit();
  mapping::save_map(o.out, map);
  std::size_t vertical = 0;
  map.for_each_cell([&](mapping::CellIndex, mapping::PatchRange r) {
    for (const mapping::Patch& patch : r) vertical += patch.is_vertical();
  });
  std::printf("patches: %zu (%zu vertical), resolution %.3g m\n", map.patch_count(), vertical,
              o.resolution);
  std::printf("computed in %.2f s\nwrote %s\n", dt, o.out.c_str());
}

}  // namespace

void add_sim(CLI::App& app) {
  CLI::App* simc = app.add_subcommand("sim", "Simulate the robot in an SDF world");
  simc->require_subcommand(1);
  auto o = std::make_shared<SimOptions>();
  auto world_and_robot = [o](CLI::App* c) {
    c->add_option("--world", o->world, "SDFormat world (.sdf)")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--robot", o->robot, "Robot description (.urdf)")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--at", o->at, "Start pose x,y,yaw in the world [m, m, rad]")
        ->capture_default_str();
    c->add_option("--seed", o->seed, "Noise seed")->capture_default_str()->check(seed_number());
    c->add_flag("--no-noise", o->no_noise, "No laser or odometry noise");
  };
  CLI::App* scan = simc->add_subcommand("scan", "Take one 3D scan (the full pan-tilt pattern)");
  world_and_robot(scan);
  scan->add_option("--out", o->out, "Output PCD (points in the sensor frame)")->required();
  scan->callback([o] { run_scan(*o); });

  CLI::App* drive =
      simc->add_subcommand("drive", "Drive a path, scanning at intervals, into a scan log");
  world_and_robot(drive);
  drive->add_option("--path", o->path, "Waypoints \"x,y;x,y;...\" in the world [m]")->required();
  drive->add_option("--scan-every", o->scan_every, "Distance between scans [m]")
      ->capture_default_str();
  drive->add_option("--log", o->log, "Output log folder")->required();
  drive->callback([o] { run_drive(*o); });

  CLI::App* truth = simc->add_subcommand("truth", "Ground-truth MLS map of a world");
  truth->add_option("--world", o->world, "SDFormat world (.sdf)")
      ->required()
      ->check(CLI::ExistingFile);
  truth->add_option("--resolution", o->resolution, "Cell size [m]")->capture_default_str();
  truth->add_option("--samples", o->samples, "Vertical rays per cell side")->capture_default_str();
  truth->add_option("--out", o->out, "Output map (.mls)")->required();
  truth->callback([o] { run_truth(*o); });
}

}  // namespace strata::apps
