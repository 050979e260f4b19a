#pragma once
/// @file A patch: one Gaussian surface estimate in a cell of the MLS map, 16 bytes.

#include <cmath>
#include <cstdint>

namespace strata::mapping {

/// The surface covers [mean - depth, mean]. Horizontal patches estimate a height with `variance`;
/// vertical ones (walls, poles, step faces) record their extent. The last fields are exploration
/// bookkeeping (DESIGN.md section 5). Kept at 16 bytes: the map holds hundreds of thousands.
struct Patch {
  float mean = 0.0f;      ///< Height of the top surface [m].
  float variance = 0.0f;  ///< Of `mean` [m^2].
  float depth = 0.0f;     ///< Vertical extent below the top [m], >= 0.
  std::int16_t last_entropy_mnat = 0;  ///< Entropy at the last exploration check [1e-3 nat].
  std::uint8_t count = 0;              ///< Measurements, saturating at 255.
  std::uint8_t state = 0;  ///< bit 0: vertical; bits 1-3: stagnation; bits 4-7: last neighbours.

  static constexpr std::uint8_t kVerticalBit = 1;

  float bottom() const { return mean - depth; }
  bool is_vertical() const { return (state & kVerticalBit) != 0; }
  void set_vertical(bool v) {
    state = static_cast<std::uint8_t>(v ? (state | kVerticalBit) : (state & ~kVerticalBit));
  }
  /// Observations in a row that improved neither entropy nor neighbour count (0..7).
  int stagnation() const { return (state >> 1) & 0x7; }
  void set_stagnation(int n) {
    const int c = n < 0 ? 0 : (n > 7 ? 7 : n);
    state = static_cast<std::uint8_t>((state & 0xF1) | (c << 1));
  }
  /// Neighbour count at the last exploration check (0..8).
  int last_neighbours() const { return state >> 4; }
  void set_last_neighbours(int n) {
    state = static_cast<std::uint8_t>((state & 0x0F) | ((n & 0xF) << 4));
  }
  void add_count(int n) {
    const int c = count + n;
    count = static_cast<std::uint8_t>(c > 255 ? 255 : c);
  }

  bool operator==(const Patch& o) const {
    return mean == o.mean && variance == o.variance && depth == o.depth &&
           last_entropy_mnat == o.last_entropy_mnat && count == o.count && state == o.state;
  }
  bool operator!=(const Patch& o) const { return !(*this == o); }
};

static_assert(sizeof(Patch) == 16, "Patch must stay 16 bytes");

}  // namespace strata::mapping
