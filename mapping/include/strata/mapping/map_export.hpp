#pragma once
/// @file Exports of the MLS map for viewers: PLY meshes (CloudCompare, MeshLab) and PNG pictures.

#include <Eigen/Core>
#include <strata/mapping/exploration_state.hpp>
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

/// How the PNG pictures are laid out. Every picture is the map from above, north (+y) up and +x to
/// the right, each cell a square of k x k pixels with the whole factor k the smallest that makes
/// the map's long side at least `min_long_side`; around it a title, axis ticks in metres, a legend
/// of the colours, a scale bar, the directions of x and y and the grid's resolution.
struct PngParams {
  int min_long_side = 800;  ///< Least length of the map's long side [px]; 1 keeps 1 px per cell.
  bool decorations = true;  ///< Title, ticks, legend, scale bar, axes; false: the map area alone.
  std::string title;        ///< Above the map; empty: what the picture shows.
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const PngParams& params);

/// Writes a top-down PNG of each cell's highest patch: its height on the height scale, vertical
/// structures darker, cells without patches light grey. Atomic.
/// @throws std::invalid_argument when the map is empty, wider than 16384 cells, or params are
/// invalid.
void export_height_png(const MlsMap& map, const std::string& path, const PngParams& params = {});

/// Writes a top-down PNG of the traversability of each cell's highest patch on viridis (dark
/// purple 0 = not traversable to yellow 1; colour-blind safe), cells unknown to the layer grey,
/// and `highlight` cells (a path) white outlined in black. Atomic.
/// @throws std::invalid_argument as export_height_png.
void export_traversability_png(const MlsMap& map, const TraversabilityMap& layer,
                               const std::string& path,
                               const std::vector<CellIndex>& highlight = {},
                               const PngParams& params = {});

/// What the exploration picture draws over the patches, all in the map frame [m] (z unused).
struct ExplorationOverlay {
  std::vector<Eigen::Vector3d> trajectory;      ///< The robot's path, drawn as a line in order.
  std::vector<Eigen::Vector3d> scan_positions;  ///< Where 3D scans were taken: dots.
  std::vector<Eigen::Vector3d> viewpoints;      ///< Chosen viewpoints in order: rings numbered 1..
};

/// Writes the exploration picture of DESIGN.md section 5: each cell coloured by the state of its
/// patches (frontier when any patch is a frontier, else the state of the highest patch: explored
/// blue, frontier orange, unexplored grey; Okabe-Ito colours), cells without patches light grey,
/// with the overlay on top, a legend and a scale bar. `state` is asked once per patch. Atomic.
/// @throws std::invalid_argument as export_height_png, or when `state` is empty.
void export_exploration_png(const MlsMap& map, const ExplorationStateFn& state,
                            const std::string& path, const ExplorationOverlay& overlay = {},
                            const PngParams& params = {});

}  // namespace strata::mapping
