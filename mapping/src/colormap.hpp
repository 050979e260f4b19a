#pragma once
// Internal: the colour scale of the exports (blue, cyan, green, yellow, red).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace strata::mapping::detail {

using Rgb = std::array<std::uint8_t, 3>;

/// Colour of v in [lo, hi] (clamped); a constant colour when the range is empty.
inline Rgb height_colour(double v, double lo, double hi) {
  static constexpr double kStops[5][3] = {
      {0.19, 0.25, 0.80}, {0.10, 0.75, 0.90}, {0.20, 0.80, 0.25}, {0.95, 0.85, 0.15}, {0.85, 0.15, 0.10}};
  double s = hi > lo ? (v - lo) / (hi - lo) : 0.5;
  s = std::clamp(s, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double f = s - i;
  Rgb c;
  for (int k = 0; k < 3; ++k) {
    const double x = kStops[i][k] * (1.0 - f) + kStops[i + 1][k] * f;
    c[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(std::lround(255.0 * x));
  }
  return c;
}

/// Red (0) through yellow (0.5) to green (1).
inline Rgb traversability_colour(double t) {
  const double s = std::clamp(t, 0.0, 1.0);
  const double r = s < 0.5 ? 1.0 : 2.0 * (1.0 - s);
  const double g = s < 0.5 ? 2.0 * s : 1.0;
  return {static_cast<std::uint8_t>(std::lround(220 * r)), static_cast<std::uint8_t>(std::lround(200 * g)),
          static_cast<std::uint8_t>(40)};
}

}  // namespace strata::mapping::detail
