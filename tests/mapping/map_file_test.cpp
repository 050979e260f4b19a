#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <strata/data/analytic_scene.hpp>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_file.hpp>

#include "test_support.hpp"

namespace strata::mapping {
namespace {

class MapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.3, -0.2, 0.6);
    const auto dirs = data::tilt_scan_directions(data::TiltScanPattern{});
    insert_scan(map_, data::simulate_scan(data::demo_room_scene(), pose, dirs, 30.0, 0.01, 3));
    ASSERT_GT(map_.patch_count(), 1000u);
    dir_ = strata::test::temp_dir("mls");
    path_ = (dir_ / "room.mls").string();
    save_map(path_, map_);
  }

  std::string load_error(const std::string& bytes) {
    const std::string p = (dir_ / "broken.mls").string();
    data::write_file_atomically(p, bytes);
    try {
      load_map(p);
    } catch (const data::ParseError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("broken.mls"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      return m;
    }
    ADD_FAILURE() << "a broken map loaded";
    return {};
  }

  MlsMap map_;
  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(MapFile, RoundTripGivesAnIdenticalMap) {
  const MlsMap back = load_map(path_);
  EXPECT_EQ(back, map_);
  EXPECT_EQ(encode_map(back), encode_map(map_));
  EXPECT_EQ(back.height_bounds(), map_.height_bounds());
}

TEST_F(MapFile, EmptyMapRoundTrips) {
  MlsParams p;
  p.resolution = 0.05;
  p.tile_size = 128;
  const MlsMap empty(p);
  const std::string path = (dir_ / "empty.mls").string();
  save_map(path, empty);
  const MlsMap back = load_map(path);
  EXPECT_EQ(back, empty);
  EXPECT_EQ(back.tile_size(), 128);
}

TEST_F(MapFile, TruncatedFilesFailWithAClearMessage) {
  const std::string bytes = data::read_file(path_);
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{10}, std::size_t{64}, bytes.size() / 2, bytes.size() - 1}) {
    const std::string m = load_error(bytes.substr(0, keep));
    EXPECT_TRUE(m.find("truncated") != std::string::npos) << m;
  }
}

TEST_F(MapFile, EveryFlippedBitIsCaught) {
  const std::string bytes = data::read_file(path_);
  for (std::size_t at = 0; at < bytes.size(); at += bytes.size() / 97 + 1) {
    std::string broken = bytes;
    broken[at] = static_cast<char>(broken[at] ^ 0x10);
    load_error(broken);
  }
}

TEST_F(MapFile, WrongVersionAndMagicAreNamed) {
  std::string bytes = data::read_file(path_);
  std::string v2 = bytes;
  const std::uint32_t two = 2;
  std::memcpy(&v2[8], &two, 4);
  EXPECT_NE(load_error(v2).find("version 2"), std::string::npos);
  std::string other = bytes;
  other[0] = 'X';
  EXPECT_NE(load_error(other).find("magic"), std::string::npos);
}

// A map of one patch, in tile `t`'s first cell at height `mean`, saved as `name`.
std::string one_patch_map(const std::filesystem::path& dir, TileIndex t, float mean,
                          const std::string& name) {
  MlsMap m;
  Patch q;
  q.mean = mean;
  q.variance = 0.01f;
  m.tile(t).set_patches(0, &q, 1);
  const std::string p = (dir / name).string();
  save_map(p, m);
  return p;
}

// What loading `path` reports, or "loaded".
std::string load_failure(const std::string& path) {
  try {
    load_map(path);
  } catch (const data::ParseError& e) {
    return e.what();
  }
  return "loaded";
}

// A tile whose cells lie beyond +-2^30 (the cell arithmetic's range) is refused: loaded, it
// crashed the planner and the viewer and hung the picture export.
TEST_F(MapFile, ATileBeyondTheMapsRangeIsNamed) {
  for (const TileIndex t : {TileIndex{0, 1 << 26}, TileIndex{-(1 << 25) - 1, 0},
                            TileIndex{std::numeric_limits<std::int32_t>::max(), 0}}) {
    const std::string e = load_failure(one_patch_map(dir_, t, 0.0f, "far.mls"));
    EXPECT_NE(e.find("beyond the map's range"), std::string::npos) << e;
  }
  // The last tiles inside load.
  for (const TileIndex t : {TileIndex{(1 << 25) - 1, 0}, TileIndex{0, -(1 << 25)}}) {
    EXPECT_EQ(load_map(one_patch_map(dir_, t, 0.0f, "edge.mls")).patch_count(), 1u);
  }
}

TEST_F(MapFile, AHeightBeyondInsertionsRangeAndWhatIsNotAFileAreNamed) {
  const std::string high = load_failure(one_patch_map(dir_, {0, 0}, 1e30f, "high.mls"));
  EXPECT_NE(high.find("beyond +-1e6 m in height"), std::string::npos) << high;
  const std::string zero = load_failure("/dev/zero");  // read until memory ran out
  EXPECT_NE(zero.find("not a regular file"), std::string::npos) << zero;
}

TEST_F(MapFile, MissingFileIsAnError) {
  EXPECT_THROW(load_map((dir_ / "none.mls").string()), std::runtime_error);
  EXPECT_THROW(save_map("/nonexistent_folder_strata/m.mls", map_), std::runtime_error);
}

}  // namespace
}  // namespace strata::mapping
