#pragma once
/// @file The exploration state of a patch (DESIGN.md section 5), as pictures and views show it.
/// mapping/ does not decide it (exploration/ does); it only draws what a caller reports.

#include <cstdint>
#include <functional>
#include <strata/mapping/neighbours.hpp>

namespace strata::mapping {

/// What exploration knows of a patch.
enum class ExplorationState : std::uint8_t {
  unexplored = 0,  ///< Seen, but not yet explored (and not next to an explored patch).
  explored = 1,    ///< Entropy below the threshold with 8 neighbours, or stagnated.
  frontier = 2,    ///< Unexplored with at least one explored neighbour.
};

/// The state of every patch of a map, asked patch by patch; must be callable for every patch of
/// the map it is used with.
using ExplorationStateFn = std::function<ExplorationState(PatchRef)>;

/// "unexplored", "explored" or "frontier".
inline const char* to_string(ExplorationState state) {
  switch (state) {
    case ExplorationState::explored:
      return "explored";
    case ExplorationState::frontier:
      return "frontier";
    case ExplorationState::unexplored:
      break;
  }
  return "unexplored";
}

}  // namespace strata::mapping
