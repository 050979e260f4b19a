#pragma once
/// @file Parameters of the multi-level surface map (DESIGN.md section 2).

#include <string>

namespace strata::mapping {

struct MlsParams {
  double resolution = 0.10;          ///< Cell side [m].
  int tile_size = 32;                ///< Cells per tile side; a power of two in [8, 1024].
  double gap = 0.30;                 ///< Two surfaces closer than this are one [m].
  double vertical_threshold = 0.10;  ///< A patch deeper than this is vertical [m].
  double max_neighbour_dz = 0.50;    ///< Largest height difference of neighbouring patches [m].
};

/// Empty when `params` are usable, otherwise a one-line description of the first bad value.
std::string validate(const MlsParams& params);

}  // namespace strata::mapping
