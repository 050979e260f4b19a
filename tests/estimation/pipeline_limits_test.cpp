// The mapping pipeline's limits: a non-finite pose, or a sensor position the map cannot hold, is
// one line of std::invalid_argument and leaves the pipeline as it was; a run killed before it
// removed its scratch scans leaves them only until the next run starts.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <strata/estimation/mapping_pipeline.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"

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

// The scratch folders under `tmp`.
std::vector<std::filesystem::path> scratch_folders(const std::filesystem::path& tmp) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(tmp)) {
    if (e.path().filename().string().rfind("strata_scans_", 0) == 0) out.push_back(e.path());
  }
  return out;
}

// TMPDIR set for one test, restored after.
struct TempDirVariable {
  std::optional<std::string> old;
  explicit TempDirVariable(const std::filesystem::path& dir) {
    if (const char* v = std::getenv("TMPDIR")) old = v;
    ::setenv("TMPDIR", dir.c_str(), 1);
  }
  ~TempDirVariable() {
    if (old) {
      ::setenv("TMPDIR", old->c_str(), 1);
    } else {
      ::unsetenv("TMPDIR");
    }
  }
};

// A run that dies without its destructors (as SIGKILL does) leaves its scratch folder with its
// scans; the next pipeline removes it, and never the folder of a pipeline that still runs.
TEST(PipelineScratch, ARunThatDiedLeavesItsScansOnlyUntilTheNextStarts) {
  const std::filesystem::path tmp = test::temp_dir("scratch");
  const TempDirVariable variable(tmp);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    MappingPipeline dying;
    dying.add_scan(floor_scan("dying"));
    ::_exit(0);  // no destructor runs
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::vector<std::filesystem::path> left = scratch_folders(tmp);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(left[0] / "000000.scan"));

  std::optional<MappingPipeline> first(std::in_place);
  const std::vector<std::filesystem::path> now = scratch_folders(tmp);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_NE(now[0], left[0]);  // the dead run's is gone, the new one's is there
  {
    const MappingPipeline second;
    EXPECT_EQ(scratch_folders(tmp).size(), 2u);  // the first one's lives on
  }
  EXPECT_EQ(scratch_folders(tmp), now);
  first.reset();
  EXPECT_TRUE(scratch_folders(tmp).empty());
}

}  // namespace
}  // namespace strata::estimation
