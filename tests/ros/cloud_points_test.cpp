// PointCloud2 decoding: steps and padding honoured, NaN points dropped, clouds strata cannot read
// refused with one line naming the field or step.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <strata/ros/cloud_points.hpp>

#include "test_support.hpp"

namespace strata::ros {
namespace {

// x, y, z at `offsets`, point_step `step`, `rows` rows of `points.size() / rows` points and
// `row_pad` bytes after each row.
sensor_msgs::PointCloud2 cloud(const std::vector<Eigen::Vector3f>& points, std::uint32_t step,
                               std::array<std::uint32_t, 3> offsets, std::uint32_t rows = 1,
                               std::uint32_t row_pad = 0) {
  sensor_msgs::PointCloud2 c;
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::PointField f;
    f.name = std::string(1, char('x' + k));
    f.offset = offsets[k];
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.height = rows;
  c.width = static_cast<std::uint32_t>(points.size() / rows);
  c.point_step = step;
  c.row_step = c.width * step + row_pad;
  c.data.assign(std::size_t(c.row_step) * rows, 0xab);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint8_t* p = c.data.data() + (i / c.width) * c.row_step + (i % c.width) * step;
    for (int k = 0; k < 3; ++k) std::memcpy(p + offsets[k], &points[i][k], 4);
  }
  return c;
}

const std::vector<Eigen::Vector3f> kPoints = {{1, 2, 3}, {NAN, 0, 0},      {4, 5, 6},
                                              {7, 8, 9}, {0, INFINITY, 0}, {-1, -2, -3}};

TEST(CloudPoints, StepsPaddingAndFieldOrderAreHonouredAndNaNsDropped) {
  const std::vector<Eigen::Vector3f> want = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {-1, -2, -3}};
  EXPECT_EQ(cloud_points(cloud(kPoints, 12, {0, 4, 8}), "c"), want);
  EXPECT_EQ(cloud_points(cloud(kPoints, 32, {16, 4, 24}), "c"), want);      // z before x, padding
  EXPECT_EQ(cloud_points(cloud(kPoints, 16, {0, 4, 8}, 2, 5), "c"), want);  // organised
  EXPECT_EQ(cloud_points(cloud(kPoints, 13, {1, 5, 9}), "c"), want);        // unaligned
}

TEST(CloudPoints, CloudsThatCannotBeReadAreRefusedNamingWhy) {
  const auto refused = [](const sensor_msgs::PointCloud2& c) {
    return test::invalid_argument_message([&] { cloud_points(c, "/cloud@1.5"); });
  };
  sensor_msgs::PointCloud2 c = cloud(kPoints, 16, {0, 4, 8});
  c.is_bigendian = 1;
  test::expect_one_line_with(refused(c), "/cloud@1.5: a big-endian PointCloud2");
  c = cloud(kPoints, 16, {0, 4, 8});
  c.fields[2].datatype = sensor_msgs::PointField::FLOAT64;
  test::expect_one_line_with(refused(c), "field z has PointField datatype 8, not FLOAT32");
  c = cloud(kPoints, 16, {0, 4, 8});
  c.fields.pop_back();
  test::expect_one_line_with(refused(c), "no field z");
  c = cloud(kPoints, 16, {0, 4, 14});
  test::expect_one_line_with(refused(c), "field z at offset 14 does not fit point_step 16");
  c = cloud(kPoints, 16, {0, 4, 8});
  c.row_step -= 1;
  test::expect_one_line_with(refused(c), "row_step 95 is less than width * point_step (96)");
  c = cloud(kPoints, 16, {0, 4, 8});
  c.data.resize(c.data.size() - 1);
  test::expect_one_line_with(refused(c), "95 bytes of data for height * row_step = 96");
  c = cloud(kPoints, 16, {0, 4, 8});
  c.width = 0xffffffffu;  // steps whose product overflows 32 bits
  EXPECT_FALSE(refused(c).empty());
}

}  // namespace
}  // namespace strata::ros
