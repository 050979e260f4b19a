#pragma once
/// @file Boxes that stand for the patches in the 3D view: flat areas merged into one box each, so
/// that a map of a million patches draws as far fewer boxes.

#include <cstdint>
#include <strata/mapping/exploration_state.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <string>
#include <vector>

namespace strata::viewer {

/// How far patches may differ and still merge into one box. Every patch of a box lies within the
/// tolerances of the box's first patch, so a box shows each of its patches to within them.
struct BlockParams {
  double height_tolerance = 0.02;          ///< Tops (and, vertical, bottoms) within this [m].
  double traversability_tolerance = 0.05;  ///< Traversability within this [1].
  double log_variance_tolerance = 0.7;     ///< |ln variance| within this [1] (a factor of 2).
  int max_side = 64;                       ///< Longest side of a box [cells], at most 255.
  double slab = 0.05;  ///< Thickness a horizontal patch is drawn with, at least its depth [m].
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const BlockParams& params);

/// What colours a patch besides its height; each part optional.
struct PatchAttributes {
  const mapping::TraversabilityMap* traversability = nullptr;  ///< Must reflect the map.
  mapping::ExplorationStateFn state;                           ///< Empty: no states.
};

/// A box of cells [x0, x0 + w) x [y0, y0 + h) spanning [bottom, top], standing for `patches`
/// patches (one per cell) of the same kind. Boxes never cross a tile boundary.
struct Block {
  std::int32_t x0 = 0, y0 = 0;   ///< First cell.
  std::uint16_t w = 1, h = 1;    ///< Size [cells].
  float top = 0.0f;              ///< Mean of the patches' tops [m].
  float bottom = 0.0f;           ///< Mean bottom; a horizontal box is top - max(depth, slab) [m].
  float traversability = -1.0f;  ///< Mean t in [0, 1]; negative when unknown.
  float variance = 0.0f;         ///< Geometric mean of the variances [m^2].
  mapping::ExplorationState state = mapping::ExplorationState::unexplored;
  bool vertical = false;
  std::uint32_t patches = 1;
};

/// The boxes of a whole map: every patch lies in exactly one box. Tiles are visited in Z-order
/// (Morton order of the tile index), so consecutive boxes are near each other, and within a tile
/// the boxes grow greedily from the lowest cell, along +x first, then +y.
/// @throws std::invalid_argument on invalid params.
std::vector<Block> make_blocks(const mapping::MlsMap& map, const PatchAttributes& attributes,
                               const BlockParams& params = {});

}  // namespace strata::viewer
