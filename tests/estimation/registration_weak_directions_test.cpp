// Registration where the geometry says little along one direction: a wall face on a cell
// boundary gets no end line in the middle of the face.

#include <gtest/gtest.h>

#include <strata/estimation/registration_map_layer.hpp>
#include <vector>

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

}  // namespace
}  // namespace strata::estimation
