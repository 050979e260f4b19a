#pragma once
/// @file Revisions and deltas of the MLS map (DESIGN.md section 2, "Revisions and deltas"): how
/// the layers derived from a map (traversability, the planner's graph and roadmap, registration's
/// local surfaces, MCL, the explored/frontier state) stay current without recomputing everything.

#include <cstddef>
#include <cstdint>
#include <strata/mapping/cell_index.hpp>
#include <strata/mapping/patch.hpp>
#include <vector>

namespace strata::mapping {

class MlsMap;

/// What one change of a map did. Every change raises the map's revision; a layer that reflects
/// `base_revision` applies the delta and then reflects `revision`. A layer handed a delta that
/// does not follow its revision (or a `full` one) recomputes in full.
struct MapDelta {
  std::uint64_t base_revision = 0;  ///< Revision of the map before the change.
  std::uint64_t revision = 0;       ///< Revision after it.
  /// Any cell may have changed (a rebuild from corrected poses, a loaded map): `cells` is empty
  /// and layers recompute in full.
  bool full = false;
  /// The cells whose patches changed, each once, in no particular order.
  std::vector<CellIndex> cells;
  /// For cells[i], old patch k (index in the cell's list before the change) became new patch
  /// old_to_new[old_begin[i] + k] (its index after the change; several old patches map to one
  /// where they merged), or kVanished. old_begin has cells.size() + 1 entries.
  std::vector<std::uint32_t> old_begin{0};
  std::vector<std::int16_t> old_to_new;
  std::vector<std::uint8_t> new_count;  ///< Patches of cells[i] after the change.

  static constexpr std::int16_t kVanished = -1;

  std::size_t size() const { return cells.size(); }
  /// No change at all.
  bool empty() const { return !full && cells.empty(); }
  /// Patches of cells[i] before the change.
  int old_count(std::size_t i) const { return static_cast<int>(old_begin[i + 1] - old_begin[i]); }
  /// Index after the change of old patch `k` of cells[i], or kVanished.
  int new_index(std::size_t i, int k) const {
    return old_to_new[old_begin[i] + static_cast<std::size_t>(k)];
  }
  /// True when a layer reflecting `layer_revision` can apply this delta incrementally.
  bool follows(std::uint64_t layer_revision) const {
    return !full && base_revision == layer_revision;
  }

  /// Records that a cell went from `old_patches` to `new_patches` (both sorted by height): each
  /// old patch maps to the new patch whose span it overlaps most, else the nearest one within
  /// `gap` [m], else kVanished. Insertion only widens, updates and merges spans, so this recovers
  /// exactly which patch each old one became.
  void add_cell(CellIndex cell, const Patch* old_patches, int old_n, const Patch* new_patches,
                int new_n, float gap);
};

/// The two changes `first` then `second` as one delta (`second.base_revision` must be
/// `first.revision`; otherwise, or when either is full, the result is full). Cells changed twice
/// map their patches through both steps.
MapDelta compose(const MapDelta& first, const MapDelta& second);

/// A whole-map change: every layer recomputes (rebuilt or replaced maps).
MapDelta full_delta(std::uint64_t base_revision, std::uint64_t revision);

/// New patch lists for a set of cells, applied as one change of the map.
struct CellEdit {
  CellIndex cell;
  std::vector<Patch> patches;  ///< Sorted by height, disjoint, at most 255; empty clears the cell.
};

/// Replaces the patches of the edited cells (each cell once; a later edit of the same cell wins)
/// as one change: raises the map's revision once and returns the delta.
MapDelta apply_edits(MlsMap& map, const std::vector<CellEdit>& edits);

/// Replaces `map` by `rebuilt` (same parameters) as one change: the revision rises past both
/// maps' revisions and the delta is full. Layers holding `map` by reference stay attached.
/// @throws std::invalid_argument when the parameters differ.
MapDelta replace_map(MlsMap& map, MlsMap rebuilt);

}  // namespace strata::mapping
