#pragma once
/// @file Exports of the MLS map for viewers: PLY meshes (CloudCompare, MeshLab) and PNG rasters.

#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>

#include <string>
#include <vector>

namespace strata::mapping {

struct PlyExportParams {
  /// Horizontal patches become quads at their height, vertical ones boxes spanning
  /// [mean - depth, mean]; colours follow the height of the top.
  double quad_shrink = 0.0;  ///< Inset of each quad/box from the cell edges [m], for a grid look.
};

/// Writes a binary little-endian PLY with coloured vertices and faces, atomically.
void export_ply(const MlsMap& map, const std::string& path, const PlyExportParams& params = {});

/// Writes a top-down PNG, one pixel per cell (north up, +x to the right): the highest patch's
/// height in colour, vertical structures darker, unknown cells transparent. Atomic.
/// @throws std::invalid_argument when the map is empty or wider than 16384 cells.
void export_height_png(const MlsMap& map, const std::string& path);

/// Writes a top-down PNG of the traversability of each cell's highest patch: red (0) through
/// yellow to green (1), unknown cells transparent; `highlight` cells (a path) in blue. Atomic.
/// @throws std::invalid_argument when the map is empty or wider than 16384 cells.
void export_traversability_png(const MlsMap& map, const TraversabilityMap& layer,
                               const std::string& path,
                               const std::vector<CellIndex>& highlight = {});

}  // namespace strata::mapping
