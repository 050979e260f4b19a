#include <algorithm>
#include <stdexcept>
#include <strata/mapping/mls_map.hpp>

namespace strata::mapping {

MlsMap::MlsMap(const MlsParams& params) : params_(params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("MlsMap: " + problem);
  tile_log2_ = 0;
  while ((1 << tile_log2_) < params.tile_size) ++tile_log2_;
  inv_resolution_ = 1.0 / params.resolution;
}

PatchRange MlsMap::patches(CellIndex c) const {
  const Tile* t = find_tile(tile_of(c));
  return t ? t->patches(local_index(c)) : PatchRange{};
}

const Tile* MlsMap::find_tile(TileIndex t) const {
  const auto it = tiles_.find(tile_key(t));
  return it == tiles_.end() ? nullptr : &it->second;
}

Tile* MlsMap::find_tile(TileIndex t) {
  const auto it = tiles_.find(tile_key(t));
  return it == tiles_.end() ? nullptr : &it->second;
}

Tile& MlsMap::tile(TileIndex t) {
  const auto [it, inserted] = tiles_.try_emplace(tile_key(t), tile_log2_);
  if (inserted) note_tile(t);
  return it->second;
}

void MlsMap::note_tile(TileIndex t) {
  if (tiles_.size() == 1) {
    bounds_ = {t, t};
    return;
  }
  bounds_.min = {std::min(bounds_.min.x, t.x), std::min(bounds_.min.y, t.y)};
  bounds_.max = {std::max(bounds_.max.x, t.x), std::max(bounds_.max.y, t.y)};
}

void MlsMap::set_patches(CellIndex c, const Patch* patches, int n) {
  if (n > 0) {
    min_height_ = std::min(min_height_, patches[0].bottom());
    max_height_ = std::max(max_height_, patches[n - 1].mean);
  }
  tile(tile_of(c)).set_patches(local_index(c), patches, n);
  ++revision_;
}

void MlsMap::for_each_tile(const std::function<void(TileIndex, const Tile&)>& fn) const {
  for (const auto& [key, t] : tiles_) fn(tile_from_key(key), t);
}

void MlsMap::for_each_cell(const std::function<void(CellIndex, PatchRange)>& fn) const {
  const int s = tile_size();
  for (const auto& [key, t] : tiles_) {
    const TileIndex ti = tile_from_key(key);
    for (int local = 0; local < t.cell_count(); ++local) {
      const PatchRange r = t.patches(local);
      if (r.empty()) continue;
      fn({ti.x * s + (local & (s - 1)), ti.y * s + (local >> tile_log2_)}, r);
    }
  }
}

std::size_t MlsMap::patch_count() const {
  std::size_t n = 0;
  for (const auto& [key, t] : tiles_) n += t.total_patches();
  return n;
}

std::size_t MlsMap::memory_bytes() const {
  // Hash node: key, value, next pointer and cached hash; plus one bucket pointer.
  std::size_t bytes = sizeof(MlsMap) + tiles_.bucket_count() * sizeof(void*);
  for (const auto& [key, t] : tiles_) {
    bytes += t.memory_bytes() + sizeof(key) + 2 * sizeof(void*);
  }
  return bytes;
}

std::optional<MlsMap::TileBounds> MlsMap::tile_bounds() const {
  if (tiles_.empty()) return std::nullopt;
  return bounds_;
}

std::optional<std::pair<float, float>> MlsMap::height_bounds() const {
  if (!(min_height_ <= max_height_)) return std::nullopt;
  return std::make_pair(min_height_, max_height_);
}

void MlsMap::shrink_to_fit() {
  for (auto& [key, t] : tiles_) t.shrink_to_fit();
}

bool MlsMap::operator==(const MlsMap& o) const {
  if (params_.resolution != o.params_.resolution || params_.tile_size != o.params_.tile_size ||
      params_.gap != o.params_.gap || params_.vertical_threshold != o.params_.vertical_threshold ||
      params_.max_neighbour_dz != o.params_.max_neighbour_dz) {
    return false;
  }
  if (patch_count() != o.patch_count()) return false;
  bool same = true;
  for_each_cell([&](CellIndex c, PatchRange r) {
    if (!same) return;
    const PatchRange q = o.patches(c);
    same = q.size() == r.size() && std::equal(r.begin(), r.end(), q.begin());
  });
  return same;
}

}  // namespace strata::mapping
