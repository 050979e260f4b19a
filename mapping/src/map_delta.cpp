#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/mls_map.hpp>
#include <unordered_map>

namespace strata::mapping {
namespace {

std::uint64_t cell_key(CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

// Overlap (positive) or minus the gap (negative) of the spans [a0, a1] and [b0, b1].
float span_overlap(float a0, float a1, float b0, float b1) {
  return std::min(a1, b1) - std::max(a0, b0);
}

}  // namespace

void MapDelta::add_cell(CellIndex cell, const Patch* old_patches, int old_n,
                        const Patch* new_patches, int new_n, float gap) {
  cells.push_back(cell);
  new_count.push_back(static_cast<std::uint8_t>(new_n));
  for (int k = 0; k < old_n; ++k) {
    const Patch& o = old_patches[k];
    int best = kVanished;
    float best_overlap = -gap;  // farther than gap: vanished
    for (int j = 0; j < new_n; ++j) {
      const float v =
          span_overlap(o.bottom(), o.mean, new_patches[j].bottom(), new_patches[j].mean);
      if (v >= best_overlap) {  // ties: the higher patch, as closest_level breaks them
        best_overlap = v;
        best = j;
      }
    }
    old_to_new.push_back(static_cast<std::int16_t>(best));
  }
  old_begin.push_back(static_cast<std::uint32_t>(old_to_new.size()));
}

MapDelta full_delta(std::uint64_t base_revision, std::uint64_t revision) {
  MapDelta d;
  d.base_revision = base_revision;
  d.revision = revision;
  d.full = true;
  return d;
}

MapDelta compose(const MapDelta& first, const MapDelta& second) {
  if (first.full || second.full || second.base_revision != first.revision) {
    return full_delta(first.base_revision, second.revision);
  }
  std::unordered_map<std::uint64_t, std::size_t> in_second;
  in_second.reserve(second.size());
  for (std::size_t i = 0; i < second.size(); ++i) in_second.emplace(cell_key(second.cells[i]), i);

  MapDelta d;
  d.base_revision = first.base_revision;
  d.revision = second.revision;
  std::vector<bool> taken(second.size(), false);
  for (std::size_t i = 0; i < first.size(); ++i) {
    d.cells.push_back(first.cells[i]);
    const auto it = in_second.find(cell_key(first.cells[i]));
    if (it == in_second.end()) {
      d.new_count.push_back(first.new_count[i]);
      for (int k = 0; k < first.old_count(i); ++k) {
        d.old_to_new.push_back(static_cast<std::int16_t>(first.new_index(i, k)));
      }
    } else {
      const std::size_t j = it->second;
      taken[j] = true;
      d.new_count.push_back(second.new_count[j]);
      for (int k = 0; k < first.old_count(i); ++k) {
        const int mid = first.new_index(i, k);
        const bool known = mid != MapDelta::kVanished && mid < second.old_count(j);
        d.old_to_new.push_back(
            static_cast<std::int16_t>(known ? second.new_index(j, mid) : MapDelta::kVanished));
      }
    }
    d.old_begin.push_back(static_cast<std::uint32_t>(d.old_to_new.size()));
  }
  for (std::size_t j = 0; j < second.size(); ++j) {
    if (taken[j]) continue;
    d.cells.push_back(second.cells[j]);
    d.new_count.push_back(second.new_count[j]);
    for (int k = 0; k < second.old_count(j); ++k) {
      d.old_to_new.push_back(static_cast<std::int16_t>(second.new_index(j, k)));
    }
    d.old_begin.push_back(static_cast<std::uint32_t>(d.old_to_new.size()));
  }
  return d;
}

MapDelta apply_edits(MlsMap& map, const std::vector<CellEdit>& edits) {
  // The last edit of each cell wins; the old patches are those before any of them.
  std::unordered_map<std::uint64_t, std::size_t> last;
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (edits[i].patches.size() > 255) {
      throw std::invalid_argument("apply_edits: more than 255 patches in cell (" +
                                  std::to_string(edits[i].cell.x) + ", " +
                                  std::to_string(edits[i].cell.y) + ")");
    }
    last[cell_key(edits[i].cell)] = i;
  }
  MapDelta d;
  d.base_revision = map.revision();
  const float gap = static_cast<float>(map.params().gap);
  float min_h = INFINITY, max_h = -INFINITY;
  std::vector<Patch> old;
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (last[cell_key(edits[i].cell)] != i) continue;
    const CellEdit& e = edits[i];
    const PatchRange before = map.patches(e.cell);
    old.assign(before.begin(), before.end());
    const int n = static_cast<int>(e.patches.size());
    if (n > 0) {
      map.tile(map.tile_of(e.cell)).set_patches(map.local_index(e.cell), e.patches.data(), n);
      min_h = std::min(min_h, e.patches.front().bottom());
      max_h = std::max(max_h, e.patches.back().mean);
    } else if (Tile* t = map.find_tile(map.tile_of(e.cell))) {
      t->set_patches(map.local_index(e.cell), nullptr, 0);
    }
    d.add_cell(e.cell, old.data(), static_cast<int>(old.size()), e.patches.data(), n, gap);
  }
  if (min_h <= max_h) map.note_heights(min_h, max_h);
  d.revision = map.raise_revision();
  return d;
}

MapDelta replace_map(MlsMap& map, MlsMap rebuilt) {
  const MlsParams& a = map.params();
  const MlsParams& b = rebuilt.params();
  if (a.resolution != b.resolution || a.tile_size != b.tile_size || a.gap != b.gap ||
      a.vertical_threshold != b.vertical_threshold || a.max_neighbour_dz != b.max_neighbour_dz) {
    throw std::invalid_argument("replace_map: the rebuilt map has other parameters");
  }
  const std::uint64_t base = map.revision();
  const std::uint64_t revision = std::max(base, rebuilt.revision()) + 1;
  map = std::move(rebuilt);
  map.revision_ = revision;
  return full_delta(base, revision);
}

}  // namespace strata::mapping
