#pragma once
/// @file The cells near a set of cells: the region a derived layer recomputes after a change.

#include <strata/mapping/cell_index.hpp>
#include <vector>

namespace strata::mapping {

/// Every cell within Chebyshev distance `radius` of one of `cells`, each once, row by row (y,
/// then x ascending). Linear in the area of the cells' bounding box grown by `radius`, so a
/// scan's 50,000 touched cells grow by 8 in a few milliseconds.
/// @throws std::invalid_argument on a negative radius.
std::vector<CellIndex> dilate_cells(const std::vector<CellIndex>& cells, int radius);

}  // namespace strata::mapping
