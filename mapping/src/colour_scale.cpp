#include <algorithm>
#include <cmath>
#include <strata/mapping/colour_scale.hpp>

namespace strata::mapping {
namespace {

/// Piecewise-linear interpolation between N evenly spaced stops (components in [0, 255]).
template <std::size_t N>
Rgb interpolate(const double (&stops)[N][3], double s) {
  const double x = std::clamp(std::isfinite(s) ? s : 0.0, 0.0, 1.0) * (N - 1);
  const std::size_t i = std::min(N - 2, static_cast<std::size_t>(x));
  const double f = x - static_cast<double>(i);
  Rgb c;
  for (std::size_t k = 0; k < 3; ++k) {
    c[k] = static_cast<std::uint8_t>(std::lround(stops[i][k] * (1.0 - f) + stops[i + 1][k] * f));
  }
  return c;
}

// matplotlib's viridis and magma sampled at 0, 1/8, ..., 1.
constexpr double kViridis[9][3] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},
                                   {49, 104, 142}, {38, 130, 142}, {31, 158, 137},
                                   {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};
constexpr double kMagma[9][3] = {{0, 0, 4},      {28, 16, 68},    {79, 18, 123},
                                 {129, 37, 129}, {181, 54, 122},  {229, 80, 100},
                                 {251, 135, 97}, {254, 194, 135}, {252, 253, 191}};
constexpr double kHeight[5][3] = {
    {48, 64, 204}, {26, 191, 230}, {51, 204, 64}, {242, 217, 38}, {217, 38, 26}};

}  // namespace

Rgb height_colour(double v, double lo, double hi) {
  return interpolate(kHeight, hi > lo ? (v - lo) / (hi - lo) : 0.5);
}

Rgb viridis(double s) { return interpolate(kViridis, s); }

Rgb magma(double s) { return interpolate(kMagma, s); }

Rgb exploration_colour(ExplorationState state) {
  switch (state) {
    case ExplorationState::explored:
      return {0, 114, 178};  // Okabe-Ito blue
    case ExplorationState::frontier:
      return {230, 159, 0};  // Okabe-Ito orange
    case ExplorationState::unexplored:
      break;
  }
  return {170, 170, 170};
}

}  // namespace strata::mapping
