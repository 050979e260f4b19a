#include <strata/data/atomic_file.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_stats.hpp>

#include <gtest/gtest.h>

#include "mapping/scenes.hpp"
#include "test_support.hpp"

namespace strata::mapping {
namespace {

MlsMap floor_and_wall() {
  MlsMap map;
  std::vector<Eigen::Vector3f> pts = test::flat(0.0f, 2.0f, 0.0f, 1.0f, 0.0f);
  test::append(pts, test::wall_x(2.05f, 0.0f, 1.0f, 0.0f, 2.0f));
  insert_scan(map, test::scan_from_world(pts, {0, 0, 1}));
  return map;
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  auto b = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])); };
  return (b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3);
}

TEST(MapExport, PlyHoldsAQuadPerHorizontalAndABoxPerVerticalPatch) {
  const MlsMap map = floor_and_wall();
  const MapStats s = compute_stats(map);
  EXPECT_EQ(s.horizontal, 200u);
  EXPECT_EQ(s.vertical, 10u);
  const std::string path = (strata::test::temp_dir("ply") / "m.ply").string();
  export_ply(map, path);
  const std::string ply = data::read_file(path);
  const std::size_t vertices = 200 * 4 + 10 * 8, faces = 200 + 10 * 6;
  EXPECT_NE(ply.find("element vertex " + std::to_string(vertices) + "\n"), std::string::npos);
  EXPECT_NE(ply.find("element face " + std::to_string(faces) + "\n"), std::string::npos);
  const std::size_t header = ply.find("end_header\n") + 11;
  EXPECT_EQ(ply.size(), header + vertices * 15 + faces * 17);
}

TEST(MapExport, PngHasOnePixelPerCell) {
  const MlsMap map = floor_and_wall();
  const std::string path = (strata::test::temp_dir("png") / "m.png").string();
  export_height_png(map, path);
  const std::string png = data::read_file(path);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(be32(png, 16), 21u);  // x: cells 0..20
  EXPECT_EQ(be32(png, 20), 10u);  // y: cells 0..9
  EXPECT_THROW(export_height_png(MlsMap{}, path), std::invalid_argument);
}

}  // namespace
}  // namespace strata::mapping
