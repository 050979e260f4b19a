#pragma once
/// @file The colour scales of strata's pictures and views, one definition for the PNG exports,
/// the PLY colours and the 3D view's legends.

#include <array>
#include <cstdint>
#include <strata/mapping/exploration_state.hpp>

namespace strata::mapping {

using Rgb = std::array<std::uint8_t, 3>;

/// Height: blue, cyan, green, yellow, red over [lo, hi] (clamped); the middle colour when the
/// range is empty.
Rgb height_colour(double v, double lo, double hi);

/// Viridis (matplotlib's, perceptually uniform and colour-blind safe) at s in [0, 1] (clamped):
/// dark purple at 0, yellow at 1. Traversability uses it: 0 = not traversable.
Rgb viridis(double s);

/// Magma (matplotlib's) at s in [0, 1] (clamped): black at 0, pale yellow at 1. Variance uses it,
/// on a log scale.
Rgb magma(double s);

/// Traversability t in [0, 1] on viridis.
inline Rgb traversability_colour(double t) { return viridis(t); }

/// Exploration states in Okabe and Ito's colour-blind safe palette: explored blue, frontier
/// orange, unexplored grey.
Rgb exploration_colour(ExplorationState state);

/// Patches without a value (traversability unknown to the layer).
inline constexpr Rgb kNoValueColour{200, 200, 200};

}  // namespace strata::mapping
