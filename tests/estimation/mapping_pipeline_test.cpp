// The mapping pipeline (DESIGN.md 7) on simulated logs with drifting odometry, with ground truth
// from the simulator, and on the real 3DTK scans from perturbed initial poses.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <strata/data/scan_log.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/register_scan_to_map.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/simulated_robot.hpp>
#include <strata/sim/world.hpp>

#include "test_support.hpp"

namespace strata::estimation {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string world_file(const std::string& name) {
  return std::string(STRATA_SOURCE_DIR) + "/data/worlds/" + name;
}
std::string pioneer() { return std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf"; }

struct SimulatedLog {
  data::ScanLog log;
  Eigen::Isometry3d T_world_odom;
  double base_height = 0;
};

void scan_into(sim::SimulatedRobot& robot, const data::TiltScanPattern& pattern,
               data::ScanLog& log) {
  robot::RobotScan sc = robot.take_scan(pattern);
  data::add_scan(log, std::move(sc.scan.points), sc.scan.stamp, sc.T_odom_base, sc.T_base_sensor,
                 robot.true_pose_for_evaluation());
}

// Drives the Pioneer through `path` (world x, y; the robot starts at the first point heading
// along the first leg) with the simulator's default odometry drift, scanning every 2 m. The
// driver sees the true pose (as a person steering it would), so the robot goes where the path
// says while its odometry drifts.
SimulatedLog simulate(const sim::RayCaster& world, const std::vector<Eigen::Vector2d>& path,
                      std::uint64_t seed) {
  robot::RobotModel model = robot::load_robot_model(pioneer());
  const double base_height = -model.ground_z();
  sim::SimRobotParams rp;
  rp.seed = seed;
  rp.lidar.seed = seed + 100;
  const Eigen::Vector2d d = path[1] - path[0];
  sim::SimulatedRobot robot(world, std::move(model), path[0].x(), path[0].y(),
                            std::atan2(d.y(), d.x()), rp);
  SimulatedLog s;
  s.T_world_odom = robot.T_world_odom_for_evaluation();
  s.base_height = base_height;
  const robot::LaserSpec& laser = robot.model().laser();
  s.log.sensor.robot = robot.model().name();
  s.log.sensor.range_sigma = laser.noise_stddev;
  s.log.sensor.min_range = laser.min_range;
  s.log.sensor.max_range = laser.max_range;
  data::TiltScanPattern pattern;
  pattern.tilt_step = 2.0 * kDeg;  // half the paper's lines: quicker, still a full 3D scan
  scan_into(robot, pattern, s.log);
  for (std::size_t k = 1; k < path.size(); ++k) {
    while (true) {
      const Eigen::Vector2d here = robot.true_pose_for_evaluation().translation().head<2>();
      const double left = (path[k] - here).norm();
      if (left < 0.05) break;
      const Eigen::Vector2d target = here + (path[k] - here) * (std::min(left, 2.0) / left);
      // The world target in the odometry frame as it has drifted by now.
      const Eigen::Isometry3d T_odom_world =
          robot.odometry() * robot.true_pose_for_evaluation().inverse();
      const Eigen::Vector3d goal = T_odom_world * Eigen::Vector3d(target.x(), target.y(), 0.0);
      const robot::FollowResult f = robot.follow_segment(goal.head<2>());
      EXPECT_EQ(f.reason, robot::StopReason::reached) << f.detail;
      if (f.reason != robot::StopReason::reached) return s;
      scan_into(robot, pattern, s.log);
    }
  }
  return s;
}

struct Run {
  std::vector<Eigen::Isometry3d> estimated;  // T_map_base = T_odom'_base
  PipelineCounts counts;
  mapping::MlsMap map;
  PoseGraph graph;
};

Run run(const SimulatedLog& s, MappingPipelineParams p = {}) {
  p.base_height = s.base_height;
  p.insert.min_range = s.log.sensor.min_range;
  p.insert.max_range = s.log.sensor.max_range;
  MappingPipeline pipeline(p);
  for (std::size_t i = 0; i < s.log.scans.size(); ++i) {
    ScanInput in;
    in.points_sensor = s.log.scans[i].points;
    in.T_odom_base = s.log.odometry.poses[i].T_world_body();
    in.T_base_sensor = s.log.T_base_sensor(i);
    in.stamp = s.log.scans[i].stamp;
    pipeline.add_scan(in);
  }
  pipeline.finish();
  return {pipeline.trajectory(), pipeline.counts(), pipeline.map(), pipeline.graph()};
}

// Translation APE (RMSE) of poses in the odometry frame against the ground truth.
double ape(const SimulatedLog& s, const std::vector<Eigen::Isometry3d>& T_odom_base) {
  double sq = 0;
  for (std::size_t i = 0; i < T_odom_base.size(); ++i) {
    const Eigen::Vector3d e = (s.T_world_odom * T_odom_base[i]).translation() -
                              s.log.ground_truth->poses[i].T_world_body().translation();
    sq += e.squaredNorm();
  }
  return std::sqrt(sq / static_cast<double>(T_odom_base.size()));
}

std::vector<Eigen::Isometry3d> odometry(const SimulatedLog& s) {
  std::vector<Eigen::Isometry3d> out;
  for (const auto& p : s.log.odometry.poses) out.push_back(p.T_world_body());
  return out;
}

// RMS height difference of the horizontal patches of `map` (odometry frame; the robot started
// heading along +x at the origin, so only the height differs from the world frame) against the
// ground truth's patch of the same cell closest in height, over the pairs within 0.15 m.
double height_rmse(const mapping::MlsMap& map, const mapping::MlsMap& truth, double dz,
                   std::size_t& pairs) {
  double sq = 0;
  pairs = 0;
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange patches) {
    const mapping::PatchRange t = truth.patches(c);
    for (const mapping::Patch& p : patches) {
      if (p.is_vertical() || p.count < 3) continue;
      double best = 0.15;
      bool found = false;
      for (const mapping::Patch& q : t) {
        if (q.is_vertical()) continue;
        const double e = p.mean + dz - q.mean;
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
  return pairs ? std::sqrt(sq / static_cast<double>(pairs)) : INFINITY;
}

void expect_better_than_odometry(const std::string& world_name,
                                 const std::vector<Eigen::Vector2d>& path, std::uint64_t seed) {
  const sim::RayCaster world(sim::load_world(world_file(world_name)));
  const SimulatedLog s = simulate(world, path, seed);
  ASSERT_GE(s.log.scans.size(), 10u);
  const Run r = run(s);
  const double e_odom = ape(s, odometry(s));
  const double e_est = ape(s, r.estimated);
  std::printf(
      "%s: %zu scans, odometry APE %.3f m, pipeline APE %.3f m, %zu of %zu registered, %zu loops\n",
      world_name.c_str(), s.log.scans.size(), e_odom, e_est, r.counts.registered,
      r.counts.scans - 1, r.counts.loop_closures);
  EXPECT_LT(3.0 * e_est, e_odom) << "odometry " << e_odom << " m, pipeline " << e_est << " m";
  // Every loop closure agrees with the true relative pose.
  for (const PoseGraphEdge& e : r.graph.edges) {
    if (e.kind != EdgeKind::loop_closure) continue;
    const Eigen::Isometry3d truth = s.log.ground_truth->poses[e.from].T_world_body().inverse() *
                                    s.log.ground_truth->poses[e.to].T_world_body();
    const Eigen::Isometry3d d = truth.inverse() * e.T_from_to;
    EXPECT_LT(d.translation().norm(), 0.05) << "loop " << e.from << "-" << e.to;
    EXPECT_LT(Eigen::AngleAxisd(d.linear()).angle(), 1.0 * kDeg)
        << "loop " << e.from << "-" << e.to;
  }
  sim::GroundTruthParams gp;
  const Eigen::Vector3d lo = s.T_world_odom.translation();
  gp.region = Eigen::AlignedBox2d(Eigen::Vector2d(lo.x() - 35, lo.y() - 35),
                                  Eigen::Vector2d(lo.x() + 35, lo.y() + 35));
  const mapping::MlsMap truth = sim::ground_truth_map(world, gp);
  std::size_t pairs = 0;
  const double h = height_rmse(r.map, truth, s.T_world_odom.translation().z(), pairs);
  std::printf("%s: map height RMSE %.4f m over %zu patches\n", world_name.c_str(), h, pairs);
  EXPECT_GT(pairs, 5000u);
  EXPECT_LT(h, 0.03);
}

TEST(MappingPipeline, IndoorLogBeatsOdometryThreefoldAndMatchesTheTruth) {
  expect_better_than_odometry(
      "indoor.sdf",
      {{0, 0}, {4.5, 0}, {4.5, 4}, {4.5, 0}, {12.5, 0}, {12.5, -4}, {12.5, 0}, {0, 0}}, 7);
}

TEST(MappingPipeline, CampusLogBeatsOdometryThreefoldAndMatchesTheTruth) {
  expect_better_than_odometry("campus.sdf",
                              {{0, 0}, {7, 0}, {7, -4}, {-7, -4}, {-7, 4}, {0, 4}, {0, 0}}, 11);
}

}  // namespace
}  // namespace strata::estimation
namespace strata::estimation {
namespace {

// Scan-to-map registration with the pipeline's parameters against the map of the earlier scans
// at their true poses, from a guess 9 cm and 2 degrees off: every scan of a drive through doors
// into rooms lands within 3 cm and 1.5 degrees, also where it first sees the far face of a thin
// wall (the cases that slid onto the near face by the wall's thickness).
TEST(MappingPipeline, RegistrationAgainstTheTrueMapOfAnIndoorDrive) {
  const sim::RayCaster world(sim::load_world(world_file("indoor.sdf")));
  const SimulatedLog s =
      simulate(world, {{0, 0}, {4.5, 0}, {4.5, 4}, {4.5, 0}, {12.5, 0}, {12.5, -4}, {12.5, 0}}, 7);
  mapping::MlsMap map;
  mapping::InsertParams ip;
  ip.min_range = s.log.sensor.min_range;
  ip.max_range = s.log.sensor.max_range;
  RegistrationMapLayer layer;
  const MappingPipelineParams pp;
  for (std::size_t i = 0; i < s.log.scans.size(); ++i) {
    const Eigen::Isometry3d T_true =
        s.T_world_odom.inverse() * s.log.ground_truth->poses[i].T_world_body();
    const Eigen::Isometry3d T_bs = s.log.T_base_sensor(i);
    if (i > 0) {
      Eigen::Isometry3d init = T_true;
      init.translation() += Eigen::Vector3d(0.08, -0.05, 0.0);
      init.linear() =
          Eigen::AngleAxisd(2 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() * init.linear();
      const FilteredCloud pre = preprocess(s.log.scans[i].points, pp.preprocess);
      const RegistrationResult r =
          register_scan_to_map(pre.points, map, layer, init * T_bs, pp.registration);
      EXPECT_TRUE(r.ok()) << "scan " << i << ": " << r.reason;
      const Eigen::Isometry3d d = (r.T_target_source * T_bs.inverse()).inverse() * T_true;
      EXPECT_LT(d.translation().norm(), 0.03) << "scan " << i;
      EXPECT_LT(Eigen::AngleAxisd(d.linear()).angle(), 1.5 * kDeg) << "scan " << i;
    }
    data::Scan sc;
    sc.points = s.log.scans[i].points;
    sc.T_world_sensor = T_true * T_bs;
    layer.update(map, mapping::insert_scan(map, sc, ip).delta);
  }
}

}  // namespace
}  // namespace strata::estimation
namespace strata::estimation {
namespace {

// Odometry exact but for the last scan, whose heading is `yaw_error` off (turned about its
// position, and 6 / -5 cm off), as odometry drifts where no laser line localizes. The pipeline
// without MCL, so that registration starts from the odometry's guess, and with a rotation gate of
// 20 degrees, so that the gate passes the correction. Returns the last scan's estimate against
// the truth: translation [m], heading [rad].
std::pair<double, double> last_scan_error(const SimulatedLog& s, double yaw_error, int retries,
                                          PipelineCounts& counts) {
  SimulatedLog bent = s;
  const std::size_t n = s.log.scans.size();
  std::vector<Eigen::Isometry3d> truth(n);
  for (std::size_t i = 0; i < n; ++i) {
    truth[i] = s.T_world_odom.inverse() * s.log.ground_truth->poses[i].T_world_body();
    Eigen::Isometry3d T = truth[i];
    if (i + 1 == n) {
      T.linear() =
          Eigen::AngleAxisd(yaw_error, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
      T.translation() += Eigen::Vector3d(0.06, -0.05, 0.0);
    }
    bent.log.odometry.poses[i] = data::StampedPose::from(bent.log.odometry.poses[i].stamp, T);
  }
  MappingPipelineParams p;
  p.use_mcl = false;
  p.loops.enabled = false;
  p.acceptance.max_rotation = 20.0 * kDeg;
  p.acceptance.retry_heading_step = 4.0 * kDeg;
  p.acceptance.retry_heading_steps = retries;
  const Run r = run(bent, p);
  counts = r.counts;
  const Eigen::Isometry3d d = truth.back().inverse() * r.estimated.back();
  return {d.translation().norm(), std::abs(std::atan2(d.linear()(1, 0), d.linear()(0, 0)))};
}

// Registration's basin ends a few degrees of heading from the truth (indoor.sdf, persistent
// odometry drift, seed 9: entering the upper left room 3.1 degrees off it converged 2.7 degrees
// off, the gates rejected that and the scan went into the map at the odometry's guess). Here,
// at the same door, the first registration from 10 degrees off is rejected likewise; from the
// guess turned by 4 and 8 degrees the pipeline finds the pose.
TEST(MappingPipeline, AHeadingBeyondRegistrationsBasinIsFoundFromTurnedGuesses) {
  const sim::RayCaster world(sim::load_world(world_file("indoor.sdf")));
  // Seed 9's first scans through the foyer, then into the door of the upper left room.
  SimulatedLog s = simulate(world,
                            {{0, 0},
                             {0.35, -0.05},
                             {0.34, -0.55},
                             {1.98, -0.37},
                             {3.52, 0.36},
                             {3.46, -0.26},
                             {4.5, 0.2},
                             {4.5, 1.4},
                             {5.06, 1.88}},
                            9);
  // The scans in the door (x > 4 m) are left out: the last one sees the room first.
  for (std::size_t k = s.log.scans.size() - 1; k-- > 0;) {
    if (s.log.ground_truth->poses[k].position.x() < 4.0) continue;
    s.log.scans.erase(s.log.scans.begin() + static_cast<std::ptrdiff_t>(k));
    s.log.odometry.poses.erase(s.log.odometry.poses.begin() + static_cast<std::ptrdiff_t>(k));
    s.log.ground_truth->poses.erase(s.log.ground_truth->poses.begin() +
                                    static_cast<std::ptrdiff_t>(k));
  }
  ASSERT_EQ(s.log.scans.size(), 8u);
  ASSERT_EQ(s.log.sensor.T_base_sensor.size(), 1u);  // one mounting for all scans
  PipelineCounts once, retried;
  const auto [t_once, yaw_once] = last_scan_error(s, -10.0 * kDeg, 0, once);
  const auto [t_retried, yaw_retried] = last_scan_error(s, -10.0 * kDeg, 2, retried);
  std::printf(
      "last scan without retries %.3f m, %.2f deg (%zu of %zu registered); with %.3f m, "
      "%.2f deg (%zu turned)\n",
      t_once, yaw_once / kDeg, once.registered, once.scans - 1, t_retried, yaw_retried / kDeg,
      retried.turned_registrations);
  EXPECT_EQ(once.registered, once.scans - 2);  // the last one rejected: in at the guess
  EXPECT_GT(yaw_once, 5.0 * kDeg);
  EXPECT_EQ(retried.registered, retried.scans - 1);
  EXPECT_EQ(retried.turned_registrations, 1u);
  EXPECT_LT(t_retried, 0.03);
  EXPECT_LT(yaw_retried, 0.5 * kDeg);
}

}  // namespace
}  // namespace strata::estimation
