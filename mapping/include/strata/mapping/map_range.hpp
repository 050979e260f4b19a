#pragma once
/// @file Checks of positions handed to the map's users (insertion, ray casting, planning): finite
/// and inside the map's range (max_coordinate), with a one-line error otherwise.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <strata/mapping/mls_map.hpp>
#include <string>

namespace strata::mapping {

/// Cell coordinates are kept within +-kMaxCell: half the int32 range, so that neighbour offsets,
/// tile arithmetic and cell spans never overflow. MlsMap::cell_at is only defined inside.
inline constexpr std::int32_t kMaxCell = std::int32_t{1} << 30;

/// Largest |coordinate| [m] a point of the stack may have: insertion's default bound
/// (InsertParams::max_abs_coordinate), and what map files, worlds and registration guesses are
/// held to. Far below the map's range; a float still resolves 6 cm there.
inline constexpr double kMaxAbsCoordinate = 1e6;

/// The map's range [m]: |x| and |y| must stay below this (1.07e8 m at 0.1 m cells).
inline double max_coordinate(const MlsMap& map) { return kMaxCell * map.resolution(); }

/// x and y are finite and inside max_coordinate(map): the points cell_at() is defined for.
inline bool in_range(const MlsMap& map, double x, double y) {
  const double r = max_coordinate(map);
  return std::abs(x) < r && std::abs(y) < r;  // false for NaN
}

/// "(x, y, z)" with two decimals, or in exponent notation when large.
std::string position_text(const Eigen::Vector3d& p);
/// A value for an error message in the shortest of fixed and exponent notation ("0.001",
/// "1e+300"; std::to_string gives 301 digits or "0.000000").
std::string value_text(double v);

/// Empty when `p` is finite and x, y are inside the map's range; otherwise "`what` (x, y, z) is
/// not finite" or "`what` (x, y, z) lies beyond the map's range of +-R m".
std::string range_problem(const MlsMap& map, const Eigen::Vector3d& p, const std::string& what);

/// @throws std::invalid_argument with `context`: range_problem(...) when there is one.
void check_in_range(const MlsMap& map, const Eigen::Vector3d& p, const std::string& what,
                    const std::string& context);

}  // namespace strata::mapping
