#pragma once
// Internal: what registration needs of an MLS map: a point cloud of its surfaces for the coarse
// stage, and for every vertical patch the wall line it lies on.

#include <Eigen/Core>
#include <cstdint>
#include <strata/mapping/mls_map.hpp>
#include <unordered_map>
#include <vector>

namespace strata::estimation::detail {

/// A vertical patch with the wall it belongs to: the vertical plane through `q` with horizontal
/// unit normal `n`, valid over [bottom, top].
struct Wall {
  float bottom = 0.0f, top = 0.0f;              ///< [m]
  Eigen::Vector2d q = Eigen::Vector2d::Zero();  ///< A point of the wall line [m].
  Eigen::Vector2d n = Eigen::Vector2d::UnitX();
};

inline std::uint64_t cell_key(mapping::CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

struct MapSurfaces {
  std::vector<Eigen::Vector3f> cloud;  ///< Patch tops, and walls sampled every cell size [m].
  std::unordered_map<std::uint64_t, std::vector<Wall>> walls;  ///< By cell_key.
};

/// Samples the map's surfaces and fits a wall line to every vertical patch that has at least two
/// overlapping vertical neighbours within `radius_cells` lying on a line (a corner or a pillar
/// gives no line and no wall residual).
MapSurfaces map_surfaces(const mapping::MlsMap& map, int radius_cells);

}  // namespace strata::estimation::detail
