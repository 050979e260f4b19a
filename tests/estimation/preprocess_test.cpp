#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <strata/estimation/preprocess.hpp>
#include <tuple>
#include <vector>

namespace strata::estimation {
namespace {

TEST(Preprocess, DropsNonFiniteAndOutOfRangePoints) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<Eigen::Vector3f> in = {{1, 0, 0},    {nan, 0, 0}, {0, inf, 0},
                                           {0.2f, 0, 0}, {0, 0, 5},   {0, 3, 0}};
  PreprocessParams p;
  p.min_range = 0.5;
  p.max_range = 5.0;
  const FilteredCloud out = preprocess(in, p);
  ASSERT_EQ(out.points.size(), 2u);  // 0.2 m is too close, 5 m is the excluded upper bound
  EXPECT_EQ(out.points[0], Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(out.points[1], Eigen::Vector3f(0, 3, 0));
  EXPECT_EQ(out.dropped_nonfinite, 2u);
  EXPECT_EQ(out.dropped_range, 2u);
}

TEST(Preprocess, VoxelDownsampleKeepsOneCentroidPerVoxel) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 0.999f);
  std::vector<Eigen::Vector3f> in;
  for (int i = 0; i < 5000; ++i) in.emplace_back(2 * u(rng), 2 * u(rng), 2 * u(rng));
  for (bool approximate : {false, true}) {
    const auto out = voxel_downsample(in, 0.5, approximate);
    std::set<std::tuple<int, int, int>> voxels;
    for (const auto& p : out) {
      voxels.insert({static_cast<int>(std::floor(p.x() / 0.5f)),
                     static_cast<int>(std::floor(p.y() / 0.5f)),
                     static_cast<int>(std::floor(p.z() / 0.5f))});
    }
    EXPECT_EQ(voxels.size(), 64u);  // every voxel of the 2 m cube is occupied, and kept
    if (!approximate) {
      EXPECT_EQ(out.size(), 64u);
    }
  }
  EXPECT_TRUE(voxel_downsample({}, 0.1).empty());
  EXPECT_THROW(voxel_downsample(in, 0.0), std::invalid_argument);
}

TEST(Preprocess, HugeExtentsStillDownsample) {
  // 1 km at 1 cm overflows VoxelGrid's 32-bit voxel index; the approximate grid takes over.
  std::vector<Eigen::Vector3f> in = {{0, 0, 0}, {0.001f, 0, 0}, {1000, 1000, 100}};
  EXPECT_EQ(voxel_downsample(in, 0.01).size(), 2u);
}

TEST(Preprocess, ValidateNamesTheBadValue) {
  EXPECT_EQ(validate(PreprocessParams{}), "");
  PreprocessParams p;
  p.voxel_size = -1;
  EXPECT_NE(validate(p).find("voxel_size"), std::string::npos);
  p = {};
  p.max_range = 0.0;
  EXPECT_NE(validate(p).find("max_range"), std::string::npos);
  EXPECT_THROW(preprocess({}, p), std::invalid_argument);
}

}  // namespace
}  // namespace strata::estimation
