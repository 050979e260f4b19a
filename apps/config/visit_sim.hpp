#pragma once
/// @file Configuration fields of the simulator's parameter structs and the scan pattern (see
/// visitor.hpp).

#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/sim/ground_truth.hpp>
#include <strata/sim/lidar.hpp>
#include <strata/sim/scan_drive.hpp>
#include <strata/sim/simulated_robot.hpp>

#include "visitor.hpp"

namespace strata::apps::config {

void visit(Visitor& v, data::TiltScanPattern& p);
void visit(Visitor& v, sim::OdometryNoise& p);
void visit(Visitor& v, sim::LidarParams& p);
void visit(Visitor& v, sim::SimRobotParams& p);
void visit(Visitor& v, sim::ScanDriveParams& p);
/// Without `region` (the world's bounding box is the default; a region is the caller's choice).
void visit(Visitor& v, sim::GroundTruthParams& p);

}  // namespace strata::apps::config
