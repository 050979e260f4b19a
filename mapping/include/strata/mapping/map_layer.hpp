#pragma once
/// @file A layer derived from the MLS map, kept current from its deltas (DESIGN.md section 2).

#include <cstdint>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/mls_map.hpp>

namespace strata::mapping {

/// What the owner of a map (the mapping pipeline) calls on each derived layer after every change,
/// in order. A layer remembers the revision it reflects; `update` applies the delta when it
/// follows that revision and recomputes in full otherwise, so that the result always equals a
/// full recomputation on `map`.
class MapLayer {
 public:
  virtual ~MapLayer() = default;
  /// Brings the layer to map.revision(); `delta` is the change that produced it.
  virtual void update(const MlsMap& map, const MapDelta& delta) = 0;
  /// Revision of the map the layer reflects.
  virtual std::uint64_t revision() const = 0;
};

}  // namespace strata::mapping
