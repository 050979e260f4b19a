// pipeline_bench, the campus part: a 100-scan drive through campus.sdf with the simulator's
// default odometry noise, through the pipeline, against the simulator's ground truth.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <strata/data/scan_log.hpp>
#include <strata/estimation/trajectory_error.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>

#include "pipeline_bench.hpp"

namespace strata::bench {
namespace {

// A loop around the campus that keeps clear of every building, lamp, tree, the abysm and the
// steep slope, and passes under the bridge and back: about 137 m (world x, y).
const std::vector<Eigen::Vector2d> kRoute = {
    {0, 0},   {12, 0}, {12, -3.5}, {-12, -3.5}, {-12, 4}, {-12, 12}, {-20, 12}, {-12, 12},
    {-3, 18}, {0, 15}, {12, 13},   {22, 10},    {14, 6},  {0, 6},    {0, 0}};

// Drives the route steering by the true pose (as a person with a remote would), so the robot
// goes where the route says while its odometry drifts, and scans every `spacing` metres.
data::ScanLog drive(const sim::RayCaster& world, int scans, double spacing, std::string& stop) {
  robot::RobotModel model =
      robot::load_robot_model(std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf");
  const double base_height = -model.ground_z();
  sim::SimulatedRobot robot(world, std::move(model), kRoute[0].x(), kRoute[0].y(), 0.0);
  data::ScanLog log;
  const robot::LaserSpec& laser = robot.model().laser();
  log.sensor.robot = robot.model().name();
  log.sensor.range_sigma = laser.noise_stddev;
  log.sensor.min_range = laser.min_range;
  log.sensor.max_range = laser.max_range;
  log.sensor.base_height = base_height;
  const auto scan = [&] {
    robot::RobotScan s = robot.take_scan(data::TiltScanPattern{});
    data::add_scan(log, std::move(s.scan.points), s.scan.stamp, s.T_odom_base, s.T_base_sensor,
                   robot.true_pose_for_evaluation());
  };
  scan();
  for (std::size_t k = 1; k < kRoute.size() && static_cast<int>(log.scans.size()) < scans; ++k) {
    while (static_cast<int>(log.scans.size()) < scans) {
      const Eigen::Vector2d here = robot.true_pose_for_evaluation().translation().head<2>();
      const double left = (kRoute[k] - here).norm();
      if (left < 0.05) break;
      const Eigen::Vector2d target = here + (kRoute[k] - here) * (std::min(left, spacing) / left);
      const Eigen::Isometry3d T_odom_world =
          robot.odometry() * robot.true_pose_for_evaluation().inverse();
      const Eigen::Vector3d goal = T_odom_world * Eigen::Vector3d(target.x(), target.y(), 0.0);
      const robot::FollowResult f = robot.follow_segment(goal.head<2>());
      if (f.reason != robot::StopReason::reached) {
        stop = std::string(robot::to_string(f.reason)) + " at waypoint " + std::to_string(k) +
               ": " + f.detail;
        return log;
      }
      scan();
    }
  }
  return log;
}

// RMS height difference of the map's horizontal patches (taken to the world by T_world_map)
// against the ground truth's horizontal patch of that cell closest in height, over the pairs
// within 0.15 m (as tests/estimation/mapping_pipeline_test.cpp).
double height_rmse(const mapping::MlsMap& map, const mapping::MlsMap& truth,
                   const Eigen::Isometry3d& T_world_map, std::size_t& pairs) {
  double sq = 0;
  pairs = 0;
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange patches) {
    const Eigen::Vector2d xy = map.cell_center(c);
    for (const mapping::Patch& p : patches) {
      if (p.is_vertical() || p.count < 3) continue;
      const Eigen::Vector3d w = T_world_map * Eigen::Vector3d(xy.x(), xy.y(), p.mean);
      double best = 0.15;
      bool found = false;
      for (const mapping::Patch& q : truth.patches(truth.cell_at(w.x(), w.y()))) {
        if (q.is_vertical()) continue;
        const double e = w.z() - q.mean;
        if (std::abs(e) < std::abs(best)) {
          best = e;
          found = true;
        }
      }
      if (!found) continue;
      sq += best * best;
      ++pairs;
    }
  });
  return pairs ? std::sqrt(sq / static_cast<double>(pairs)) : NAN;
}

}  // namespace

nlohmann::json bench_campus(const std::string& log_dir, int scans, PipelineRun& run) {
  const sim::RayCaster world(
      sim::load_world(std::string(STRATA_SOURCE_DIR) + "/data/worlds/campus.sdf"));
  std::string stop;
  if (!std::filesystem::exists(std::filesystem::path(log_dir) / "sensor.yaml")) {
    const Clocks t0 = clocks_now();
    const data::ScanLog log = drive(world, scans, 1.35, stop);
    data::write_scan_log(log_dir, log);
    std::printf("simulated %zu scans of the campus route in %.1f s%s%s\n", log.scans.size(),
                (clocks_now() - t0).wall, stop.empty() ? "" : "; stopped: ", stop.c_str());
  }
  run = run_source(log_dir, data::SourceFormat::scan_log);
  nlohmann::json j = stage_table("campus log", run);

  const Eigen::Isometry3d T_world_map = *run.truth.front() * run.trajectory.front().inverse();
  std::vector<Eigen::Isometry3d> truth;
  for (const auto& t : run.truth) truth.push_back(T_world_map.inverse() * *t);
  const estimation::TrajectoryError est = estimation::trajectory_error(run.trajectory, truth);
  const estimation::TrajectoryError odo = estimation::trajectory_error(run.odometry, truth);
  sim::GroundTruthParams gp;
  const mapping::MlsMap truth_map = sim::ground_truth_map(world, gp);
  std::size_t pairs = 0;
  const double rmse = height_rmse(run.map, truth_map, T_world_map, pairs);
  std::printf(
      "campus log: APE %.3f m (max %.3f m; odometry %.3f m), %zu registered, %zu failures, %zu "
      "loop closures\n",
      est.ape.rmse, est.ape.max, odo.ape.rmse, run.counts.registered,
      run.counts.registration_failures, run.counts.loop_closures);
  std::printf("campus log: map height RMSE %.4f m over %zu patches; %zu patches in the map\n\n",
              rmse, pairs, run.map.patch_count());
  j["drive_stop"] = stop;
  j["ape_rmse_m"] = est.ape.rmse;
  j["ape_max_m"] = est.ape.max;
  j["odometry_ape_rmse_m"] = odo.ape.rmse;
  j["map_height_rmse_m"] = rmse;
  j["map_height_pairs"] = pairs;
  j["patches"] = run.map.patch_count();
  j["loop_closures"] = run.counts.loop_closures;
  j["registered"] = run.counts.registered;
  j["registration_failures"] = run.counts.registration_failures;
  return j;
}

}  // namespace strata::bench
