#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/pcd_io.hpp>

#include "test_support.hpp"

namespace strata::data {
namespace {

std::vector<Eigen::Vector3f> random_points(int n) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-50.f, 50.f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

class PcdRoundTrip : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdRoundTrip, PointsAndViewpointSurvive) {
  const auto pts = random_points(1000);
  Eigen::Isometry3d vp =
      Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  const std::string path = (test::temp_dir("pcd") / "c.pcd").string();
  write_pcd(path, pts, GetParam(), vp);
  const PcdCloud c = read_pcd(path);
  ASSERT_EQ(c.points.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(c.points[i], pts[i]);
  EXPECT_TRUE(c.viewpoint.isApprox(vp, 1e-12));
}

INSTANTIATE_TEST_SUITE_P(Encodings, PcdRoundTrip,
                         ::testing::Values(PcdEncoding::ascii, PcdEncoding::binary));

TEST(Pcd, AsciiWithExtraFieldsAndNan) {
  const std::string path = (test::temp_dir("pcd") / "a.pcd").string();
  write_file_atomically(path,
                        "VERSION 0.7\nFIELDS intensity x y z\nSIZE 4 4 4 4\nTYPE F F F F\n"
                        "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
                        "5 1 2 3\n6 nan nan nan\n");
  const PcdCloud c = read_pcd(path);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_TRUE(std::isnan(c.points[1].x()));
}

// Found by fuzz_pcd: a header line of a vertical tab split into no words, and the keyword was
// read from an empty vector.
TEST(Pcd, HeaderLinesOfOtherWhitespaceAreBlank) {
  const std::string path = (test::temp_dir("pcd") / "ws.pcd").string();
  write_file_atomically(path,
                        "\v\nVERSION 0.7\n\f \nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                        "WIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_EQ(read_pcd(path).points.at(0), Eigen::Vector3f(1, 2, 3));
  write_file_atomically(path, "\v");
  EXPECT_THROW(read_pcd(path), ParseError);
}

// Found by fuzz_pcd (ASan: heap-buffer-overflow): a DATA line that ends the file, without a
// newline, put the data one byte past the end, so the bytes left wrapped round to 2^64 - 1 and
// binary_compressed read its sizes beyond the buffer. With no data after it there is none.
TEST(Pcd, ADataLineThatEndsTheFileHoldsNoData) {
  const std::string path = (test::temp_dir("pcd") / "end.pcd").string();
  const std::string header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  for (const char* data : {"binary_compressed", "binary", "ascii"}) {
    write_file_atomically(path, header + "WIDTH 1\nPOINTS 1\nDATA " + data);
    EXPECT_THROW(read_pcd(path), ParseError) << data;
    write_file_atomically(path, header + "WIDTH 0\nPOINTS 0\nDATA " + data);
    if (std::string(data) == "binary_compressed") {
      EXPECT_THROW(read_pcd(path), ParseError) << "the compressed header is missing";
    } else {
      EXPECT_TRUE(read_pcd(path).points.empty()) << data;
    }
  }
}

// Issue 11: counts far beyond the data are one-line errors, never allocations of their size.
TEST(Pcd, ExtremeCountsAreErrorsBeforeAnyAllocation) {
  const std::string path = (test::temp_dir("pcd") / "huge.pcd").string();
  const std::string fields = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  auto message = [&](const std::string& text) {
    write_file_atomically(path, text);
    try {
      read_pcd(path);
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string points = "WIDTH 1000000000000\nHEIGHT 1\nPOINTS 1000000000000\n";
  EXPECT_NE(message(fields + points + "DATA ascii\n1 2 3\n").find("huge.pcd: POINTS says"),
            std::string::npos);
  EXPECT_NE(message(fields + points + "DATA binary\n0123456789ab").find("file ends early"),
            std::string::npos);
  EXPECT_NE(
      message(fields + "WIDTH 4294967296\nHEIGHT 4294967296\nDATA ascii\n").find("WIDTH x HEIGHT"),
      std::string::npos);
  EXPECT_NE(message("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 "
                    "4611686018427387904\nWIDTH 1\nDATA binary\n")
                .find("huge.pcd:5: COUNT 4611686018427387904 is too large"),
            std::string::npos);
  // 350 million points claim 4.2 GB uncompressed from 4 compressed bytes.
  const std::string compressed = fields + "WIDTH 350000000\nHEIGHT 1\nPOINTS 350000000\n" +
                                 "DATA binary_compressed\n" + std::string("\x04\0\0\0", 4) +
                                 std::string("\0\xea\x56\xfa", 4) + "\x03" + "abcd";
  EXPECT_NE(message(compressed).find("is more than 4 compressed bytes can hold"), std::string::npos)
      << message(compressed);
}

TEST(Pcd, MalformedFilesGiveOneLineWithPlace) {
  const auto dir = test::temp_dir("pcd");
  const std::string path = (dir / "bad.pcd").string();
  const std::string header =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
      "POINTS 3\n";
  write_file_atomically(path, header + "DATA binary\n" + std::string(20, '\0'));  // needs 36
  try {
    read_pcd(path);
    FAIL();
  } catch (const ParseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.pcd: at byte"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  write_file_atomically(path, header + "DATA ascii\n1 2 3\n4 5\n7 8 9\n");
  try {
    read_pcd(path);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pcd:11:"), std::string::npos) << e.what();
  }
  write_file_atomically(path,
                        "FIELDS a b\nSIZE 4 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n");
  EXPECT_THROW(read_pcd(path), ParseError);  // no x field
  write_file_atomically(path, "hello world\n");
  EXPECT_THROW(read_pcd(path), ParseError);
  write_file_atomically(path, header + "DATA zip\n");
  EXPECT_THROW(read_pcd(path), ParseError);
}

TEST(PcdRealData, ReadsBinaryAndAsciiFilesOfOtherTools) {
  const auto fast = test::shared_data("fast_gicp_scan_pair");
  const auto pcl = test::shared_data("pcl_registration_pairs");
  if (!fast || !pcl) GTEST_SKIP() << test::missing_data_message("fast_gicp_scan_pair");
  // SOURCE.md: binary x y z intensity, target 69,088 points, source 69,792.
  EXPECT_EQ(read_pcd(*fast + "/251370668.pcd").points.size(), 69088u);
  EXPECT_EQ(read_pcd(*fast + "/251371071.pcd").points.size(), 69792u);
  const PcdCloud bunny = read_pcd(*pcl + "/bun0.pcd");
  EXPECT_EQ(bunny.points.size(), 397u);
  EXPECT_NEAR(bunny.points[0].x(), 0.0054215998f, 1e-9f);
}

}  // namespace
}  // namespace strata::data
