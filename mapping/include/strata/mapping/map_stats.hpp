#pragma once
/// @file Summary figures of a map (what `strata map info` prints).

#include <Eigen/Core>
#include <cstddef>
#include <strata/mapping/mls_map.hpp>

namespace strata::mapping {

struct MapStats {
  std::size_t tiles = 0;
  std::size_t cells = 0;  ///< Cells holding at least one patch.
  std::size_t patches = 0;
  std::size_t horizontal = 0;
  std::size_t vertical = 0;
  std::size_t multi_level_cells = 0;              ///< Cells with more than one patch.
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< Bounds of the patches [m] (cell edges).
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::size_t memory_bytes = 0;
};

MapStats compute_stats(const MlsMap& map);

}  // namespace strata::mapping
