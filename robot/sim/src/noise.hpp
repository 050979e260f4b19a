#pragma once
// Counter-based Gaussian noise: the draw for (seed, index) is the same on every thread and in
// every order, so simulated scans are reproducible however the rays are split up.

#include <cmath>
#include <cstdint>

namespace strata::sim::detail {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Standard normal draw number `index` of stream `seed` (Box-Muller on two hashed uniforms).
inline double gaussian(std::uint64_t seed, std::uint64_t index) {
  const std::uint64_t a = splitmix64(seed * 0xD1B54A32D192ED03ull ^ (2 * index));
  const std::uint64_t b = splitmix64(a ^ (2 * index + 1));
  const double u1 = (static_cast<double>(a >> 11) + 1.0) * (1.0 / 9007199254740993.0);  // (0, 1]
  const double u2 = static_cast<double>(b >> 11) * (1.0 / 9007199254740992.0);          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace strata::sim::detail
