#include "visit_sim.hpp"

#include "visit_mapping.hpp"

namespace strata::apps::config {

// The sweep only: a robot scans with its laser's own beams, field of view and range
// (robot::scan_pattern_for), so keys for those would be read and never used.
void visit(Visitor& v, data::TiltScanPattern& p) {
  v.value("pan_count", p.pan_count);
  v.value("tilt_min", p.tilt_min);
  v.value("tilt_max", p.tilt_max);
  v.value("tilt_step", p.tilt_step);
}

void visit(Visitor& v, sim::OdometryNoise& p) {
  v.value("translation", p.translation);
  v.value("yaw_per_metre", p.yaw_per_metre);
  v.value("yaw_per_turn", p.yaw_per_turn);
  v.value("persistent", p.persistent);
}

void visit(Visitor& v, sim::LidarParams& p) {
  v.value("noise", p.noise);
  v.value("seed", p.seed);
  v.value("parallel", p.parallel);
}

void visit(Visitor& v, sim::SimRobotParams& p) {
  v.value("speed", p.speed);
  v.value("turn_rate", p.turn_rate);
  v.value("step", p.step);
  v.value("step_limit", p.step_limit);
  v.value("max_slope", p.max_slope);
  v.value("wall_slope", p.wall_slope);
  v.value("goal_tolerance", p.goal_tolerance);
  v.section("odometry", p.odometry);
  v.section("lidar", p.lidar);
  v.value("seed", p.seed);
}

void visit(Visitor& v, sim::ScanDriveParams& p) {
  v.value("scan_every", p.scan_every);
  v.section("pattern", p.pattern);
}

void visit(Visitor& v, sim::GroundTruthParams& p) {
  v.section("map", p.map);
  v.value("samples_per_side", p.samples_per_side);
  v.value("variance", p.variance);
}

}  // namespace strata::apps::config
