#pragma once
// A simulated scan log for the tests that read logs (build-map, ROS bags): six scans of a drive
// around the foyer of indoor.sdf, on half the paper's laser lines (quicker, still full 3D scans).

#include <gtest/gtest.h>

#include <cmath>
#include <strata/data/scan_log.hpp>
#include <strata/robot/robot_model.hpp>
#include <strata/sim/scan_drive.hpp>
#include <strata/sim/world.hpp>
#include <string>

namespace strata::test {

inline data::ScanLog foyer_drive_log() {
  const sim::RayCaster world(
      sim::load_world(std::string(STRATA_SOURCE_DIR) + "/data/worlds/indoor.sdf"));
  sim::SimulatedRobot robot(
      world,
      robot::load_robot_model(std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf"), 0.0,
      0.0, 0.0);
  sim::ScanDriveParams p;
  p.scan_every = 1.2;
  p.pattern.tilt_step = 2.0 * M_PI / 180.0;
  const sim::ScanDriveResult r = sim::drive_and_scan(robot, {{-3.0, 0.0}, {-3.0, 2.5}}, p);
  EXPECT_EQ(r.stop.reason, robot::StopReason::reached);
  return r.log;
}

}  // namespace strata::test
