#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/exploration/exploration_layer.hpp>
#include <strata/mapping/parallel_for.hpp>
#include <strata/mapping/patch_index.hpp>
#include <strata/mapping/patch_math.hpp>

#include "explored_rule.hpp"

namespace strata::exploration {
namespace {

using mapping::CellIndex;
using mapping::Patch;
using mapping::PatchRef;

std::uint64_t cell_key(CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

CellIndex cell_from_key(std::uint64_t k) {
  return {static_cast<std::int32_t>(static_cast<std::uint32_t>(k >> 32)),
          static_cast<std::int32_t>(static_cast<std::uint32_t>(k & 0xffffffffu))};
}

// The highest old patch of delta cell i that became new patch j, or -1 (a new patch).
int top_source(const mapping::MapDelta& d, std::size_t i, int j, int& sources) {
  int top = -1;
  sources = 0;
  for (int k = 0; k < d.old_count(i); ++k) {
    if (d.new_index(i, k) == j) {
      top = k;
      ++sources;
    }
  }
  return top;
}

}  // namespace

std::string validate(const FrontierParams& p) {
  if (!std::isfinite(p.explored_entropy)) {
    return "explored_entropy must be finite, got " + std::to_string(p.explored_entropy);
  }
  if (p.stagnation_observations < 0 || p.stagnation_observations > 255) {
    return "stagnation_observations must be in 0..255 (0: off), got " +
           std::to_string(p.stagnation_observations);
  }
  if (!(p.min_entropy_decrease >= 0.0) || !std::isfinite(p.min_entropy_decrease)) {
    return "min_entropy_decrease must be >= 0 nat, got " + std::to_string(p.min_entropy_decrease);
  }
  if (p.min_frontier_cluster < 1) {
    return "min_frontier_cluster must be >= 1 patch, got " + std::to_string(p.min_frontier_cluster);
  }
  return {};
}

ExplorationLayer::ExplorationLayer(const FrontierParams& params) : params_(params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("ExplorationLayer: " + problem);
}

const ExplorationLayer::TileState* ExplorationLayer::slot(const PatchRef& ref,
                                                          std::uint32_t& k) const {
  if (tile_log2_ < 0 || ref.index < 0) return nullptr;
  const auto it =
      tiles_.find(mapping::tile_key({ref.cell.x >> tile_log2_, ref.cell.y >> tile_log2_}));
  if (it == tiles_.end()) return nullptr;
  const std::int32_t mask = (1 << tile_log2_) - 1;
  const auto local =
      static_cast<std::size_t>(((ref.cell.y & mask) << tile_log2_) | (ref.cell.x & mask));
  k = it->second.first[local] + static_cast<std::uint32_t>(ref.index);
  return k < it->second.first[local + 1] ? &it->second : nullptr;
}

ExplorationLayer::TileState* ExplorationLayer::slot(const PatchRef& ref, std::uint32_t& k) {
  return const_cast<TileState*>(static_cast<const ExplorationLayer*>(this)->slot(ref, k));
}

std::optional<PatchState> ExplorationLayer::state(const PatchRef& ref) const {
  std::uint32_t k = 0;
  const TileState* t = slot(ref, k);
  return t ? std::optional<PatchState>(t->state[k]) : std::nullopt;
}

std::optional<PatchHistory> ExplorationLayer::history(const PatchRef& ref) const {
  std::uint32_t k = 0;
  const TileState* t = slot(ref, k);
  return t ? std::optional<PatchHistory>(t->history[k]) : std::nullopt;
}

std::size_t ExplorationLayer::size() const {
  std::size_t n = 0;
  for (const auto& [key, t] : tiles_) n += t.state.size();
  return n;
}

std::size_t ExplorationLayer::count(PatchState s) const {
  std::size_t n = 0;
  for (const auto& [key, t] : tiles_)
    n += static_cast<std::size_t>(std::count(t.state.begin(), t.state.end(), s));
  return n;
}

std::vector<PatchRef> ExplorationLayer::frontier_patches() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(tiles_.size());
  for (const auto& [key, t] : tiles_) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  std::vector<PatchRef> out;
  const int size = 1 << std::max(tile_log2_, 0);
  for (const std::uint64_t key : keys) {
    const TileState& t = tiles_.at(key);
    const mapping::TileIndex ti = mapping::tile_from_key(key);
    for (std::size_t c = 0; c + 1 < t.first.size(); ++c) {
      for (std::uint32_t k = t.first[c]; k < t.first[c + 1]; ++k) {
        if (t.state[k] != PatchState::frontier) continue;
        const int local = static_cast<int>(c);
        out.push_back({{ti.x * size + (local & (size - 1)), ti.y * size + (local >> tile_log2_)},
                       static_cast<int>(k - t.first[c])});
      }
    }
  }
  return out;
}

bool ExplorationLayer::operator==(const ExplorationLayer& o) const {
  if (tiles_.size() != o.tiles_.size()) return false;
  if (!tiles_.empty() && tile_log2_ != o.tile_log2_) return false;
  for (const auto& [key, t] : tiles_) {
    const auto it = o.tiles_.find(key);
    if (it == o.tiles_.end()) return false;
    const TileState& u = it->second;
    if (t.first != u.first || t.seen != u.seen || t.history != u.history || t.state != u.state)
      return false;
  }
  return true;
}

void ExplorationLayer::update(const mapping::MlsMap& map, const mapping::MapDelta& delta) {
  if (tiles_.empty()) tile_log2_ = map.tile_log2();
  if (!delta.follows(revision_) || delta.revision != map.revision() ||
      tile_log2_ != map.tile_log2()) {
    recompute(map);
    return;
  }
  apply_delta(map, delta);
  classify_region(map, delta.cells);
  revision_ = map.revision();
}

void ExplorationLayer::apply_delta(const mapping::MlsMap& map, const mapping::MapDelta& delta) {
  // The delta's cells by tile, each as (local index, position in the delta).
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, std::size_t>>> by_tile;
  for (std::size_t i = 0; i < delta.size(); ++i) {
    const CellIndex c = delta.cells[i];
    by_tile[mapping::tile_key(map.tile_of(c))].push_back({map.local_index(c), i});
  }
  const int cells = 1 << (2 * tile_log2_);
  const int size = 1 << tile_log2_;
  std::vector<std::int64_t> touched_at(static_cast<std::size_t>(cells), -1);
  for (const auto& [key, list] : by_tile) {
    const mapping::TileIndex ti = mapping::tile_from_key(key);
    const mapping::Tile* tile = map.find_tile(ti);
    const auto old_it = tiles_.find(key);
    const TileState* old = old_it == tiles_.end() ? nullptr : &old_it->second;
    for (const auto& [local, i] : list)
      touched_at[static_cast<std::size_t>(local)] = static_cast<std::int64_t>(i);

    TileState fresh;
    fresh.first.resize(static_cast<std::size_t>(cells) + 1);
    std::uint32_t n = 0;
    for (int c = 0; c < cells; ++c) {
      fresh.first[static_cast<std::size_t>(c)] = n;
      n += tile ? static_cast<std::uint32_t>(tile->patch_count(c)) : 0u;
    }
    fresh.first[static_cast<std::size_t>(cells)] = n;
    fresh.seen.resize(n);
    fresh.history.resize(n);
    fresh.state.assign(n, PatchState::unexplored);
    for (int c = 0; c < cells; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      const std::uint32_t begin = fresh.first[uc], count = fresh.first[uc + 1] - begin;
      const std::uint32_t old_begin = old ? old->first[uc] : 0;
      const std::uint32_t old_count = old ? old->first[uc + 1] - old_begin : 0;
      const std::int64_t i = touched_at[uc];
      if (i < 0) {  // untouched: the same patches as before
        if (old_count != count) {
          throw std::logic_error(
              "ExplorationLayer::update: the layer does not match the map outside the delta's "
              "cells; recompute it");
        }
        for (std::uint32_t k = 0; k < count; ++k) {
          fresh.seen[begin + k] = old->seen[old_begin + k];
          fresh.history[begin + k] = old->history[old_begin + k];
          fresh.state[begin + k] = old->state[old_begin + k];
        }
        continue;
      }
      const auto di = static_cast<std::size_t>(i);
      if (static_cast<std::uint32_t>(delta.old_count(di)) != old_count) {
        throw std::logic_error(
            "ExplorationLayer::update: the delta's old patches do not match the layer");
      }
      const CellIndex cell{ti.x * size + (c & (size - 1)), ti.y * size + (c >> tile_log2_)};
      const mapping::PatchRange now =
          tile ? tile->patches(c) : mapping::PatchRange{};  // cleared cells
      for (std::uint32_t j = 0; j < count; ++j) {
        int sources = 0;
        const int top = top_source(delta, di, static_cast<int>(j), sources);
        const Patch& p = now[static_cast<int>(j)];
        PatchHistory h;
        if (top >= 0) h = old->history[old_begin + static_cast<std::uint32_t>(top)];
        const bool observed =
            top < 0 || sources > 1 || p != old->seen[old_begin + static_cast<std::uint32_t>(top)];
        if (observed) {
          detail::observe(h, top < 0, p, mapping::neighbour_count(map, {cell, static_cast<int>(j)}),
                          params_);
        }
        fresh.seen[begin + j] = p;
        fresh.history[begin + j] = h;
      }
    }
    for (const auto& [local, i] : list) touched_at[static_cast<std::size_t>(local)] = -1;
    if (n == 0) {
      tiles_.erase(key);
    } else {
      tiles_[key] = std::move(fresh);
    }
  }
}

void ExplorationLayer::classify_region(const mapping::MlsMap& map,
                                       const std::vector<CellIndex>& touched) {
  // Explored depends on the cell and its 8 neighbours (neighbour count), frontier on the
  // neighbours' explored state: so explored changes within 1 cell of a change, frontier within 2.
  std::unordered_map<std::uint64_t, std::uint8_t> dist;
  dist.reserve(touched.size() * 25);
  for (const CellIndex c : touched) {
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const auto d = static_cast<std::uint8_t>(std::max(std::abs(dx), std::abs(dy)));
        auto [it, inserted] = dist.try_emplace(cell_key({c.x + dx, c.y + dy}), d);
        if (!inserted) it->second = std::min(it->second, d);
      }
    }
  }
  for (const auto& [key, d] : dist) {
    if (d > 1) continue;
    const CellIndex cell = cell_from_key(key);
    const mapping::PatchRange patches = map.patches(cell);
    for (int j = 0; j < patches.size(); ++j) {
      std::uint32_t k = 0;
      TileState* t = slot({cell, j}, k);
      if (!t) throw std::logic_error("ExplorationLayer::update: a patch near the delta is missing");
      const bool explored =
          detail::is_explored(patches[j], mapping::neighbour_count(map, {cell, j}), t->history[k],
                              params_, detail::hidden_top(map, {cell, j}),
                              detail::unknown_top_beside_known_ground(map, {cell, j}));
      t->state[k] = explored ? PatchState::explored : PatchState::unexplored;
    }
  }
  for (const auto& [key, d] : dist) {
    const CellIndex cell = cell_from_key(key);
    const int n = map.patches(cell).size();
    for (int j = 0; j < n; ++j) {
      std::uint32_t k = 0;
      TileState* t = slot({cell, j}, k);
      if (!t) throw std::logic_error("ExplorationLayer::update: a patch near the delta is missing");
      if (t->state[k] == PatchState::explored) continue;
      bool frontier = false;
      for (const auto& nb : mapping::neighbours8(map, {cell, j})) {
        if (nb && state(*nb) == PatchState::explored) {
          frontier = true;
          break;
        }
      }
      t->state[k] = frontier ? PatchState::frontier : PatchState::unexplored;
    }
  }
}

void ExplorationLayer::recompute(const mapping::MlsMap& map) {
  const bool keep = tile_log2_ == map.tile_log2();
  tile_log2_ = map.tile_log2();
  const mapping::PatchIndex index = mapping::build_patch_index(map);
  const std::size_t n = index.size();
  const int cells = 1 << (2 * tile_log2_);
  const int size = 1 << tile_log2_;
  const float gap = static_cast<float>(map.params().gap);

  // Histories carried over by span matching, tile by tile; a flat copy for classification.
  std::vector<PatchHistory> history(n);
  std::unordered_map<std::uint64_t, TileState> fresh_tiles;
  mapping::MapDelta match;
  for (std::size_t s = 0; s < index.tiles.size(); ++s) {
    const mapping::TileIndex ti = index.tiles[s];
    const std::uint64_t key = mapping::tile_key(ti);
    const mapping::Tile* tile = map.find_tile(ti);
    const auto old_it = keep ? tiles_.find(key) : tiles_.end();
    const TileState* old = old_it == tiles_.end() ? nullptr : &old_it->second;
    TileState fresh;
    fresh.first = index.cell_first[s];
    const std::uint32_t count = fresh.first.back();
    if (count == 0) continue;
    fresh.seen.resize(count);
    fresh.history.resize(count);
    fresh.state.assign(count, PatchState::unexplored);
    for (int c = 0; c < cells; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      const std::uint32_t begin = fresh.first[uc], m = fresh.first[uc + 1] - begin;
      if (m == 0) continue;
      const mapping::PatchRange now = tile->patches(c);
      const std::uint32_t old_begin = old ? old->first[uc] : 0;
      const int old_n = old ? static_cast<int>(old->first[uc + 1] - old_begin) : 0;
      match.cells.clear();
      match.old_begin.assign(1, 0);
      match.old_to_new.clear();
      match.new_count.clear();
      const CellIndex cell{ti.x * size + (c & (size - 1)), ti.y * size + (c >> tile_log2_)};
      if (old_n > 0)
        match.add_cell(cell, &old->seen[old_begin], old_n, now.begin(), now.size(), gap);
      for (std::uint32_t j = 0; j < m; ++j) {
        const Patch& p = now[static_cast<int>(j)];
        const std::size_t flat = index.tile_start[s] + begin + j;
        int sources = 0;
        const int top = old_n > 0 ? top_source(match, 0, static_cast<int>(j), sources) : -1;
        PatchHistory h;
        if (top >= 0) {
          h = old->history[old_begin + static_cast<std::uint32_t>(top)];
        } else {  // never observed: its present values, no stagnation
          h.entropy = static_cast<float>(mapping::patch_entropy(p.variance));
          h.neighbours = static_cast<std::uint8_t>(detail::indexed_neighbours(index, flat));
        }
        fresh.seen[begin + j] = p;
        fresh.history[begin + j] = h;
        history[flat] = h;
      }
    }
    fresh_tiles.emplace(key, std::move(fresh));
  }

  // Classification of every patch: explored first, then frontier from the neighbours' state.
  std::vector<PatchState> state(n, PatchState::unexplored);
  mapping::parallel_for(n, [&](std::size_t i) {
    const PatchRef ref = index.refs[i];
    const Patch& p = map.patches(ref.cell)[ref.index];
    if (detail::is_explored(p, detail::indexed_neighbours(index, i), history[i], params_,
                            detail::hidden_top(map, ref),
                            detail::unknown_top_beside_known_ground(map, ref))) {
      state[i] = PatchState::explored;
    }
  });
  std::vector<PatchState> final_state = state;
  mapping::parallel_for(n, [&](std::size_t i) {
    if (state[i] == PatchState::explored) return;
    for (const std::int32_t nb : index.neighbours[i]) {
      if (nb >= 0 && state[static_cast<std::size_t>(nb)] == PatchState::explored) {
        final_state[i] = PatchState::frontier;
        return;
      }
    }
  });
  for (std::size_t s = 0; s < index.tiles.size(); ++s) {
    const auto it = fresh_tiles.find(mapping::tile_key(index.tiles[s]));
    if (it == fresh_tiles.end()) continue;
    std::copy(final_state.begin() + static_cast<std::ptrdiff_t>(index.tile_start[s]),
              final_state.begin() +
                  static_cast<std::ptrdiff_t>(index.tile_start[s] + it->second.state.size()),
              it->second.state.begin());
  }
  tiles_ = std::move(fresh_tiles);
  revision_ = map.revision();
}

}  // namespace strata::exploration
