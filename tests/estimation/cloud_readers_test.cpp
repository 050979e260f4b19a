// The VTK POLYDATA and KITTI .bin readers that strata register uses: good files round-trip,
// malformed ones fail naming the file and the line or byte offset.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <strata/data/kitti_reader.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/vtk_reader.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace strata::data {
namespace {

std::string write(const std::filesystem::path& dir, const std::string& name,
                  const std::string& bytes) {
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string floats(const std::vector<float>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

// what() of the ParseError thrown by fn, or "" when nothing was thrown.
template <typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader = "# vtk DataFile Version 3.0\ndata\nASCII\nDATASET POLYDATA\n";

TEST(VtkReader, ReadsPointsOverAnyLineLayout) {
  const auto dir = test::temp_dir("vtk");
  const std::string path = write(dir, "ok.vtk",
                                 std::string(kHeader) +
                                     "POINTS 3 float\n1 2 3\n4 5\n6 7 8 9 \n"
                                     "VERTICES 3 6\n1 0\n1 1\n1 2\n");
  const auto points = read_vtk_points(path);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_EQ(points[2], Eigen::Vector3f(7, 8, 9));
}

TEST(VtkReader, MalformedFilesNameTheLine) {
  const auto dir = test::temp_dir("vtk");
  const std::string bad_number =
      write(dir, "a.vtk", std::string(kHeader) + "POINTS 2 float\n1 2 3\n4 x 6\n");
  EXPECT_NE(error_of([&] { read_vtk_points(bad_number); }).find("a.vtk:7: not a number: 'x'"),
            std::string::npos);
  const std::string short_block =
      write(dir, "b.vtk", std::string(kHeader) + "POINTS 3 float\n1 2 3\n4 5 6\n");
  EXPECT_NE(error_of([&] { read_vtk_points(short_block); }).find("b.vtk:7: POINTS declares 3"),
            std::string::npos);
  const std::string binary =
      write(dir, "c.vtk", "# vtk DataFile Version 3.0\ndata\nBINARY\nDATASET POLYDATA\n");
  EXPECT_NE(error_of([&] { read_vtk_points(binary); }).find("c.vtk:3: BINARY"), std::string::npos);
  const std::string grid =
      write(dir, "d.vtk", "# vtk DataFile Version 3.0\ndata\nASCII\nDATASET STRUCTURED_GRID\n");
  EXPECT_NE(error_of([&] { read_vtk_points(grid); }).find("d.vtk:4: expected 'DATASET POLYDATA'"),
            std::string::npos);
  const std::string not_vtk = write(dir, "e.vtk", "ply\n");
  EXPECT_NE(error_of([&] { read_vtk_points(not_vtk); }).find("e.vtk:1:"), std::string::npos);
  const std::string inf = write(dir, "f.vtk", std::string(kHeader) + "POINTS 1 float\n1 inf 3\n");
  EXPECT_NE(error_of([&] { read_vtk_points(inf); }).find("f.vtk:6: non-finite"), std::string::npos);
  // Issue 11: a count the file cannot hold is an error before anything is reserved for it.
  const std::string huge =
      write(dir, "g.vtk", std::string(kHeader) + "POINTS 1000000000000 float\n1 2 3\n");
  EXPECT_NE(error_of([&] { read_vtk_points(huge); }).find("g.vtk:5: POINTS 1000000000000 is more"),
            std::string::npos);
}

TEST(KittiReader, ReadsBothLayouts) {
  const auto dir = test::temp_dir("kitti");
  const std::string xyz = write(dir, "xyz.bin", floats({1, 2, 3, 4, 5, 6, 7, 8, 9}));
  const auto a = read_kitti_bin(xyz);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[2], Eigen::Vector3f(7, 8, 9));
  const std::string xyzi = write(dir, "xyzi.bin", floats({1, 2, 3, 0.5f, 4, 5, 6, 0.25f}));
  const auto b = read_kitti_bin(xyzi);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[1], Eigen::Vector3f(4, 5, 6));
  // 48 bytes fit both layouts: intensities in [0, 1] decide, or the caller does.
  const std::string both =
      write(dir, "both.bin", floats({1, 2, 3, 0.1f, 4, 5, 6, 0.2f, 7, 8, 9, 0.3f}));
  EXPECT_EQ(read_kitti_bin(both).size(), 3u);
  EXPECT_EQ(read_kitti_bin(both, KittiLayout::xyz).size(), 4u);
}

TEST(KittiReader, MalformedFilesNameTheOffset) {
  const auto dir = test::temp_dir("kitti");
  const std::string truncated = write(dir, "t.bin", floats({1, 2, 3, 4, 5}));  // 20 bytes
  EXPECT_NE(error_of([&] { read_kitti_bin(truncated); }).find("t.bin: at byte 12: size 20 bytes"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_kitti_bin(truncated, KittiLayout::xyzi); }).find("at byte 16"),
            std::string::npos);
  const std::string nan = write(dir, "n.bin", floats({1, 2, 3, 4, std::nanf(""), 6}));
  EXPECT_NE(error_of([&] { read_kitti_bin(nan); }).find("n.bin: at byte 12: non-finite"),
            std::string::npos);
}

}  // namespace
}  // namespace strata::data
