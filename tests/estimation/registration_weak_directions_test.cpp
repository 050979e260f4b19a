// Registration where the geometry says little along one direction: a wall face on a cell
// boundary gets no end line in the middle of the face, and a direction only a few points
// support is held at the initial guess (refine.min_direction_support) with a covariance that
// says so.

#include <gtest/gtest.h>

#include <strata/estimation/register_scan_to_map.hpp>
#include <strata/estimation/registration_map_layer.hpp>
#include <vector>

#include "estimation/registration_helpers.hpp"
#include "mapping/terrain.hpp"

namespace strata::estimation {
namespace {

using mapping::test::surface_patch;
using mapping::test::wall_patch;

bool has_end_line_along_y(const RegistrationMapLayer& layer, mapping::CellIndex c) {
  const std::vector<WallLine>* walls = layer.walls(c);
  if (!walls) return false;
  for (const WallLine& w : *walls) {
    if (std::abs(w.n.y()) > 0.9) return true;
  }
  return false;
}

// A building (cells x >= 30, y 10-50) whose west face lies on the boundary x = 3.0 m: its points
// filled column 30 along the south half of the face and column 29 along the north half, ground
// all around. Where column 29's share begins (y = 30) the cell ahead holds ground, but the face
// goes on beside it in column 30: no end. The building's corners are ends.
TEST(RegistrationWallEnds, AFaceOnACellBoundaryEndsOnlyAtItsCorners) {
  const mapping::MlsMap map = mapping::test::terrain(0, 60, 0, 60, [](int x, int y) {
    const bool building = y >= 10 && y <= 50;
    if (building && x == 29 && y >= 30) return std::vector<mapping::Patch>{wall_patch(0.0f, 2.5f)};
    if (building && x == 30 && y < 30) return std::vector<mapping::Patch>{wall_patch(0.0f, 2.5f)};
    if (building && x >= 30) return std::vector<mapping::Patch>{};  // inside
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  });
  const RegistrationMapLayer layer(map);
  EXPECT_FALSE(has_end_line_along_y(layer, {29, 30}));
  for (int y = 12; y <= 48; ++y) {
    EXPECT_FALSE(has_end_line_along_y(layer, {29, y})) << "cell 29, " << y;
    EXPECT_FALSE(has_end_line_along_y(layer, {30, y})) << "cell 30, " << y;
  }
  EXPECT_TRUE(has_end_line_along_y(layer, {29, 50}));  // the north-west corner
  EXPECT_TRUE(has_end_line_along_y(layer, {30, 10}));  // the south-west corner
}

// A corridor along x (walls in cells y = 5 and 25, their faces on the cells' centres at 0.55
// and 2.55 m) with a wall 0.3 m low and 0.3 m wide across it at x = 4.05 m: nine points of a
// scan from x = 2 m say where along the corridor it is. Registered from 8 cm along the corridor
// and 5 cm across it, the walls correct y; x is held at the guess and its variance is 1 m^2.
// Trusted (min_direction_support 0), the nine points take x to the truth and claim
// centimetres.
TEST(RegistrationWeakDirections, ADirectionFewPointsSupportIsHeldAtTheGuess) {
  const mapping::MlsMap map = mapping::test::terrain(0, 60, 0, 30, [](int x, int y) {
    if (y == 5 || y == 25) return std::vector<mapping::Patch>{wall_patch(0.0f, 2.5f)};
    if (y < 5 || y > 25) return std::vector<mapping::Patch>{};
    if (x == 40 && y >= 14 && y <= 16) return std::vector<mapping::Patch>{wall_patch(0.0f, 0.3f)};
    return std::vector<mapping::Patch>{surface_patch(0.0f)};
  });
  const RegistrationMapLayer layer(map);
  std::vector<Eigen::Vector3f> world;
  for (int i = 5; i <= 55; ++i) {
    const float x = 0.1f * static_cast<float>(i) + 0.03f;
    for (int j = 7; j <= 24; ++j) {
      if (i >= 39 && i <= 41 && j >= 13 && j <= 17) continue;  // no floor under the low wall
      world.emplace_back(x, 0.1f * static_cast<float>(j) + 0.05f, 0.0f);
    }
    for (float z = 0.3f; z < 2.4f; z += 0.1f) {
      world.emplace_back(x, 0.55f, z);
      world.emplace_back(x, 2.55f, z);
    }
  }
  for (const float y : {1.45f, 1.55f, 1.65f}) {
    for (const float z : {0.05f, 0.15f, 0.25f}) world.emplace_back(4.05f, y, z);
  }
  const Eigen::Vector3d sensor(2.0, 1.55, 0.6), offset(0.08, 0.05, 0.0);

  const RegistrationResult held = test::register_seen_from(world, sensor, map, layer, offset);
  ASSERT_TRUE(held.ok()) << to_string(held.failure) << ": " << held.reason;
  EXPECT_EQ(held.held_directions, 1);
  const Eigen::Vector3d at = held.T_target_source.translation();
  EXPECT_NEAR(at.x(), sensor.x() + offset.x(), 0.005);
  EXPECT_NEAR(at.y(), sensor.y(), 0.01);
  EXPECT_NEAR(at.z(), sensor.z(), 0.01);
  EXPECT_GT(held.covariance(3, 3), 0.9);  // 1 m^2 along the held direction, nearly x
  EXPECT_LT(held.covariance(4, 4), 1e-3);

  RegistrationParams trusting;
  trusting.refine.min_direction_support = 0.0;
  const RegistrationResult free =
      test::register_seen_from(world, sensor, map, layer, offset, trusting);
  ASSERT_TRUE(free.ok()) << to_string(free.failure) << ": " << free.reason;
  EXPECT_EQ(free.held_directions, 0);
  EXPECT_LT((free.T_target_source.translation() - sensor).norm(), 0.02);
  EXPECT_LT(free.covariance(3, 3), 1e-3);

  RegistrationParams bad;
  bad.refine.min_direction_support = -1.0;
  EXPECT_NE(validate(bad).find("min_direction_support"), std::string::npos);
}

}  // namespace
}  // namespace strata::estimation
