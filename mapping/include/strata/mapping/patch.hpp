#pragma once
/// @file A patch: one Gaussian surface estimate in a cell of the MLS map, 16 bytes.

#include <cmath>
#include <cstdint>

namespace strata::mapping {

/// The surface covers [mean - depth, mean]. Horizontal patches estimate a height with `variance`;
/// vertical ones (walls, poles, step faces) record their extent. The last fields are exploration
/// bookkeeping (DESIGN.md section 5). Kept at 16 bytes: the map holds hundreds of thousands.
struct Patch {
  float mean = 0.0f;                   ///< Height of the top surface [m].
  float variance = 0.0f;               ///< Of `mean` [m^2].
  float depth = 0.0f;                  ///< Vertical extent below the top [m], >= 0.
  std::int16_t last_entropy_mnat = 0;  ///< Entropy at the last exploration check [1e-3 nat].
  std::uint8_t count = 0;              ///< Measurements, saturating at 255.
  std::uint8_t state = 0;  ///< bit 0: vertical; bit 1: top seen only from below; bits 2-7: 0.

  static constexpr std::uint8_t kVerticalBit = 1;
  static constexpr std::uint8_t kTopSeenFromBelowBit = 2;

  float bottom() const { return mean - depth; }
  bool is_vertical() const { return (state & kVerticalBit) != 0; }
  void set_vertical(bool v) {
    state = static_cast<std::uint8_t>(v ? (state | kVerticalBit) : (state & ~kVerticalBit));
  }
  /// No point at the top came from a sensor above it (since the top last rose): a flat surface
  /// seen only from below is its underside (a deck over the road, a table), a slope so seen may
  /// be either side, and what lies on top is unknown. Insertion keeps it (insert_height); a
  /// patch made otherwise (tests, ground truth, maps saved before the flag) has it clear.
  bool top_seen_from_below() const { return (state & kTopSeenFromBelowBit) != 0; }
  void set_top_seen_from_below(bool b) {
    state = static_cast<std::uint8_t>(b ? (state | kTopSeenFromBelowBit)
                                        : (state & ~kTopSeenFromBelowBit));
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
