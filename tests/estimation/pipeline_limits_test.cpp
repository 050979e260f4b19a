// The mapping pipeline's limits: a non-finite pose, or a sensor position the map cannot hold, is
// one line of std::invalid_argument and leaves the pipeline as it was.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <strata/estimation/mapping_pipeline.hpp>
#include <string>

namespace strata::estimation {
namespace {

// A flat 4 x 4 m floor 0.5 m below the sensor, in the sensor frame.
ScanInput floor_scan(const std::string& name) {
  ScanInput in;
  in.name = name;
  for (float x = -2.0f; x < 2.0f; x += 0.05f) {
    for (float y = -2.0f; y < 2.0f; y += 0.05f) in.points_sensor.emplace_back(x, y, -0.5f);
  }
  return in;
}

std::string error_of(MappingPipeline& pipeline, const ScanInput& in) {
  try {
    pipeline.add_scan(in);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return {};
}

TEST(PipelineLimits, NaNAndFarPosesAreErrorsThatLeaveThePipelineUnchanged) {
  MappingPipeline pipeline;
  ScanInput nan_pose = floor_scan("nan");
  nan_pose.T_odom_base.translation().y() = std::numeric_limits<double>::quiet_NaN();
  std::string m = error_of(pipeline, nan_pose);
  EXPECT_NE(m.find("scan 'nan' has a non-finite pose"), std::string::npos) << m;
  ScanInput far = floor_scan("far");
  far.T_odom_base.translation().x() = 5e9;
  m = error_of(pipeline, far);
  EXPECT_NE(m.find("scan 'far' has its sensor at (5e+09, 0, 0), beyond 1000000"), std::string::npos)
      << m;
  EXPECT_EQ(m.find('\n'), std::string::npos);
  EXPECT_EQ(pipeline.graph().nodes.size(), 0u);
  EXPECT_EQ(pipeline.map().patch_count(), 0u);
  // A good scan afterwards is the first one.
  const ScanReport r = pipeline.add_scan(floor_scan("good"));
  EXPECT_EQ(r.index, 0u);
  EXPECT_EQ(pipeline.graph().nodes.size(), 1u);
  EXPECT_GT(pipeline.map().patch_count(), 0u);
}

}  // namespace
}  // namespace strata::estimation
