#pragma once
/// @file The explored / frontier state of every patch: a layer derived from the MLS map and kept
/// current from its deltas (DESIGN.md sections 2 and 5, paper section 3.1).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <strata/exploration/frontier_params.hpp>
#include <strata/mapping/exploration_state.hpp>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/map_layer.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/neighbours.hpp>
#include <unordered_map>
#include <vector>

namespace strata::exploration {

/// unexplored, explored or frontier; the pictures and views of mapping/ and viewer/ draw the
/// same states (mapping::to_string names them).
using PatchState = mapping::ExplorationState;

/// What the stagnation rule remembers of a patch between observations.
///
/// An *observation* of a patch is an incremental map delta (a scan) that changed the patch: it
/// is new, it absorbed other patches, or its mean, variance, depth or count differ from before.
/// A scan that only touched its cell (say, it measured the table top above the floor) does not
/// observe the floor patch. At each observation the patch's entropy and neighbour count are
/// compared with the best of its earlier observations (lowest entropy, most neighbours); when
/// neither improved on them, `stagnation` counts up, otherwise it restarts at 0.
struct PatchHistory {
  float entropy = 0.0f;            ///< Lowest at any observation [nat].
  std::uint8_t neighbours = 0;     ///< Most at any observation (0..8).
  std::uint8_t stagnation = 0;     ///< Observations in a row that improved neither (saturates).
  std::uint16_t observations = 0;  ///< Observations in all (saturates at 65535).

  bool operator==(const PatchHistory& o) const {
    return entropy == o.entropy && neighbours == o.neighbours && stagnation == o.stagnation &&
           observations == o.observations;
  }
};

/// Explored, frontier and unexplored patches of one map, with the history the stagnation rule
/// needs. The mapping pipeline calls update() after every change of the map.
///
/// The history lives here, not in the map's patch bookkeeping fields: layers see the map as
/// const, and no observation can be recovered from a map. It follows each patch through the
/// delta's old-to-new indices; a patch that absorbed others takes the history of the highest of
/// them (as mapping::merge_patches keeps the upper patch's estimate). When a delta does not
/// follow the layer (a missed change, a rebuilt map), recompute() carries the histories over by
/// matching each cell's patches as they were with those of the map by span overlap (the rule of
/// MapDelta::add_cell), without counting an observation. The explored and frontier state is then
/// exactly what a classification of the whole map with these histories gives.
///
/// A value type; const methods are thread-safe.
class ExplorationLayer final : public mapping::MapLayer {
 public:
  /// @throws std::invalid_argument when validate(params) reports a problem.
  explicit ExplorationLayer(const FrontierParams& params = {});

  /// Applies `delta` when it follows revision() (the cells it touched are observed, then the
  /// state within 2 cells of them is classified anew), otherwise recompute(map). Afterwards the
  /// layer reflects map.revision().
  void update(const mapping::MlsMap& map, const mapping::MapDelta& delta) override;
  std::uint64_t revision() const override { return revision_; }

  /// Re-derives every patch from `map`: histories carried over by span matching (no observation
  /// counted), every state classified anew. What update() does on a delta it cannot follow.
  void recompute(const mapping::MlsMap& map);

  const FrontierParams& params() const { return params_; }

  /// State of a patch; nullopt when the layer does not hold it.
  std::optional<PatchState> state(const mapping::PatchRef& ref) const;
  /// History of a patch; nullopt when the layer does not hold it.
  std::optional<PatchHistory> history(const mapping::PatchRef& ref) const;

  /// Every frontier patch, ordered by tile key, cell and level (deterministic).
  std::vector<mapping::PatchRef> frontier_patches() const;
  /// Patches held.
  std::size_t size() const;
  /// Patches in `state`.
  std::size_t count(PatchState state) const;

  /// Same patches, histories and states (the revisions may differ).
  bool operator==(const ExplorationLayer& other) const;
  bool operator!=(const ExplorationLayer& other) const { return !(*this == other); }

 private:
  /// Storage of one tile of the map: per cell the offset of its first patch (cells + 1
  /// entries), then per patch the patch as last seen, its history and state.
  struct TileState {
    std::vector<std::uint32_t> first;
    std::vector<mapping::Patch> seen;
    std::vector<PatchHistory> history;
    std::vector<PatchState> state;
  };

  /// Position of a patch in the storage; nullptr when not held.
  const TileState* slot(const mapping::PatchRef& ref, std::uint32_t& k) const;
  TileState* slot(const mapping::PatchRef& ref, std::uint32_t& k);
  void apply_delta(const mapping::MlsMap& map, const mapping::MapDelta& delta);
  void classify_region(const mapping::MlsMap& map, const std::vector<mapping::CellIndex>& touched);

  FrontierParams params_;
  std::uint64_t revision_ = 0;
  int tile_log2_ = -1;  // of the map, once seen
  std::unordered_map<std::uint64_t, TileState> tiles_;
};

}  // namespace strata::exploration
