#pragma once
/// @file Traversability of every patch (DESIGN.md section 3, paper section 2.1).

#include <cmath>
#include <cstdint>
#include <optional>
#include <strata/mapping/cell_index.hpp>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace strata::mapping {

/// Defaults fit an ActivMedia Pioneer 2-AT (0.50 x 0.49 m, about 0.1 m step, 25 degree slope).
struct TraversabilityParams {
  double max_slope = 25.0 * M_PI / 180.0;  ///< Slope at which t_s reaches 0 [rad].
  double max_roughness = 0.0025;  ///< Mean squared height residual at which t_r reaches 0 [m^2].
  double max_step = 0.10;         ///< Largest height difference to a neighbour [m].
  double robot_height = 0.60;     ///< Free space the robot needs above a patch [m].
  double robot_radius = 0.245;    ///< Half the robot's width: obstacles grow by this [m].
  double kernel_sigma = 1.0;      ///< Std-dev of the 3 x 3 propagation kernel [cells].
  int iterations = -1;            ///< K propagation passes; -1: from robot_radius (see below).
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const TraversabilityParams& params);

/// K. The fewer-than-8-neighbours rule already zeroes the cells next to an obstacle, whose centres
/// lie half a cell from its face; each pass zeroes one more ring, so K = ceil((r - res/2) / res) -
/// 1 zeroes exactly the cells whose centres lie closer than the robot radius r to the obstacle. A
/// door exactly one robot wide keeps its middle cell.
int propagation_iterations(const TraversabilityParams& params, double resolution);

/// How far a change of one cell moves traversability [cells]: a base value reads two rings of
/// neighbours (a vertical patch passes only where its neighbours stand level too), then K
/// propagation passes spread it K more.
int change_reach(const TraversabilityParams& params, double resolution);

/// t(p) in [0, 1] for every patch of a map: `base` is t_s t_r t_o before propagation, `value`
/// after it. Laid out like the map's tiles; a value type.
class TraversabilityMap {
 public:
  /// Propagated traversability of a patch; nullopt when the patch is unknown to this layer.
  std::optional<float> value(PatchRef ref) const;
  /// t_s * t_r * t_o before propagation.
  std::optional<float> base(PatchRef ref) const;
  /// Patches held.
  std::size_t size() const;
  /// Same values for the same patches (the revisions may differ).
  bool operator==(const TraversabilityMap& other) const;

  /// Revision of the map these values reflect (MlsMap::revision).
  std::uint64_t revision = 0;

  /// Storage of one tile: per cell the offset of its first patch (cells + 1 entries).
  struct TileLayer {
    std::vector<std::uint32_t> first;
    std::vector<float> base;
    std::vector<float> value;
  };
  int tile_log2 = 5;
  std::unordered_map<std::uint64_t, TileLayer> tiles;

 private:
  /// The tile layer holding `ref` and the patch's offset in it; nullptr when unknown.
  const TileLayer* slot(PatchRef ref, std::uint32_t& k) const;
};

/// The traversability of every patch of `map`. Runs on all hardware threads.
/// @throws std::invalid_argument on invalid params.
TraversabilityMap compute_traversability(const MlsMap& map,
                                         const TraversabilityParams& params = {});

/// Brings `layer` (computed for the map before a scan) up to date after the scan changed the cells
/// `touched`: recomputes the cells within change_reach of them, from the base values within
/// change_reach + K, and gives exactly what compute_traversability gives on the new map.
void update_traversability(TraversabilityMap& layer, const MlsMap& map,
                           const std::vector<CellIndex>& touched,
                           const TraversabilityParams& params = {});

/// The same from a map delta (DESIGN.md 2): incremental when the delta follows the layer's
/// revision, a full recomputation otherwise (a full delta, a missed change). Afterwards the layer
/// reflects map.revision().
void update_traversability(TraversabilityMap& layer, const MlsMap& map, const MapDelta& delta,
                           const TraversabilityParams& params = {});

}  // namespace strata::mapping
