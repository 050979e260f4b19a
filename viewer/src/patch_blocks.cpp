#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/viewer/patch_blocks.hpp>

namespace strata::viewer {
namespace {

using mapping::CellIndex;
using mapping::Patch;
using mapping::PatchRange;

/// What decides whether two patches may share a box.
struct Key {
  float top, bottom, t, log_var;
  mapping::ExplorationState state;
  bool vertical;
};

/// Interleaves the bits of x and y (Z-order).
std::uint64_t morton(std::uint32_t x, std::uint32_t y) {
  std::uint64_t m = 0;
  for (int b = 0; b < 32; ++b) {
    m |= static_cast<std::uint64_t>((x >> b) & 1u) << (2 * b);
    m |= static_cast<std::uint64_t>((y >> b) & 1u) << (2 * b + 1);
  }
  return m;
}

/// The patches of one tile with their keys, and which of them a box already holds.
class TileMerger {
 public:
  TileMerger(const mapping::MlsMap& map, mapping::TileIndex tile, const PatchAttributes& attributes,
             const BlockParams& params)
      : params_(params), side_(map.tile_size()), origin_{tile.x * side_, tile.y * side_} {
    first_.assign(static_cast<std::size_t>(side_ * side_) + 1, 0);
    for (int ly = 0; ly < side_; ++ly) {
      for (int lx = 0; lx < side_; ++lx) {
        const CellIndex c{origin_.x + lx, origin_.y + ly};
        const PatchRange patches = map.patches(c);
        for (int i = 0; i < patches.size(); ++i)
          keys_.push_back(key_of(c, i, patches[i], attributes));
        first_[static_cast<std::size_t>(ly * side_ + lx) + 1] =
            static_cast<std::uint32_t>(keys_.size());
      }
    }
    used_.assign(keys_.size(), 0);
  }

  void merge(std::vector<Block>& out) {
    for (int ly = 0; ly < side_; ++ly) {
      for (int lx = 0; lx < side_; ++lx) {
        for (std::uint32_t k = begin(lx, ly); k < begin(lx, ly) + count(lx, ly); ++k) {
          if (!used_[k]) out.push_back(grow(lx, ly, k));
        }
      }
    }
  }

 private:
  std::uint32_t begin(int lx, int ly) const {
    return first_[static_cast<std::size_t>(ly * side_ + lx)];
  }
  std::uint32_t count(int lx, int ly) const {
    return first_[static_cast<std::size_t>(ly * side_ + lx) + 1] - begin(lx, ly);
  }

  Key key_of(CellIndex c, int i, const Patch& p, const PatchAttributes& a) const {
    Key k{};
    k.top = p.mean;
    k.vertical = p.is_vertical();
    k.bottom =
        k.vertical ? p.bottom() : p.mean - std::max(p.depth, static_cast<float>(params_.slab));
    k.t = -1.0f;
    if (a.traversability) {
      if (const auto t = a.traversability->value({c, i})) k.t = *t;
    }
    k.log_var = std::log(std::max(p.variance, 1e-12f));
    k.state = a.state ? a.state({c, i}) : mapping::ExplorationState::unexplored;
    return k;
  }

  bool fits(const Key& seed, const Key& k) const {
    const auto h = static_cast<float>(params_.height_tolerance);
    if (k.vertical != seed.vertical || k.state != seed.state) return false;
    if (std::abs(k.top - seed.top) > h) return false;
    if (k.vertical && std::abs(k.bottom - seed.bottom) > h) return false;
    if ((k.t < 0.0f) != (seed.t < 0.0f)) return false;
    if (k.t >= 0.0f &&
        std::abs(k.t - seed.t) > static_cast<float>(params_.traversability_tolerance))
      return false;
    return std::abs(k.log_var - seed.log_var) <= static_cast<float>(params_.log_variance_tolerance);
  }

  /// The free patch of a cell that fits the seed with the closest top, or -1.
  std::int64_t find(int lx, int ly, const Key& seed) const {
    std::int64_t best = -1;
    float best_d = 0.0f;
    for (std::uint32_t k = begin(lx, ly); k < begin(lx, ly) + count(lx, ly); ++k) {
      if (used_[k] || !fits(seed, keys_[k])) continue;
      const float d = std::abs(keys_[k].top - seed.top);
      if (best < 0 || d < best_d) best = k, best_d = d;
    }
    return best;
  }

  Block grow(int lx, int ly, std::uint32_t seed_index) {
    const Key seed = keys_[seed_index];
    const int limit = std::min(params_.max_side, side_);
    std::vector<std::uint32_t> members{seed_index};
    used_[seed_index] = 1;
    int x1 = lx;
    while (x1 + 1 < side_ && x1 + 1 - lx < limit) {
      const std::int64_t k = find(x1 + 1, ly, seed);
      if (k < 0) break;
      members.push_back(static_cast<std::uint32_t>(k));
      used_[static_cast<std::size_t>(k)] = 1;
      ++x1;
    }
    int y1 = ly;
    std::vector<std::uint32_t> row;
    while (y1 + 1 < side_ && y1 + 1 - ly < limit) {
      row.clear();
      for (int x = lx; x <= x1; ++x) {
        const std::int64_t k = find(x, y1 + 1, seed);
        if (k < 0) break;
        row.push_back(static_cast<std::uint32_t>(k));
      }
      if (row.size() != static_cast<std::size_t>(x1 - lx + 1)) break;
      for (std::uint32_t k : row) used_[k] = 1;
      members.insert(members.end(), row.begin(), row.end());
      ++y1;
    }
    return summarize(members, lx, ly, x1, y1, seed);
  }

  Block summarize(const std::vector<std::uint32_t>& members, int lx, int ly, int x1, int y1,
                  const Key& seed) const {
    double top = 0, bottom = 0, t = 0, log_var = 0;
    for (std::uint32_t k : members) {
      top += keys_[k].top;
      bottom += keys_[k].bottom;
      t += keys_[k].t;
      log_var += keys_[k].log_var;
    }
    const double n = static_cast<double>(members.size());
    Block b;
    b.x0 = origin_.x + lx;
    b.y0 = origin_.y + ly;
    b.w = static_cast<std::uint16_t>(x1 - lx + 1);
    b.h = static_cast<std::uint16_t>(y1 - ly + 1);
    b.top = static_cast<float>(top / n);
    b.bottom = static_cast<float>(bottom / n);
    b.traversability = seed.t < 0.0f ? -1.0f : static_cast<float>(t / n);
    b.variance = static_cast<float>(std::exp(log_var / n));
    b.state = seed.state;
    b.vertical = seed.vertical;
    b.patches = static_cast<std::uint32_t>(members.size());
    return b;
  }

  const BlockParams& params_;
  int side_;
  CellIndex origin_;
  std::vector<std::uint32_t> first_;  // per cell: index of its first key (cells + 1 entries)
  std::vector<Key> keys_;
  std::vector<std::uint8_t> used_;
};

}  // namespace

std::string validate(const BlockParams& p) {
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!non_negative(p.height_tolerance))
    return "height_tolerance must be >= 0 m, got " + std::to_string(p.height_tolerance);
  if (!non_negative(p.traversability_tolerance))
    return "traversability_tolerance must be >= 0, got " +
           std::to_string(p.traversability_tolerance);
  if (!non_negative(p.log_variance_tolerance))
    return "log_variance_tolerance must be >= 0, got " + std::to_string(p.log_variance_tolerance);
  if (p.max_side < 1 || p.max_side > 255)
    return "max_side must be in [1, 255] cells, got " + std::to_string(p.max_side);
  if (!std::isfinite(p.slab) || p.slab <= 0.0)
    return "slab must be > 0 m, got " + std::to_string(p.slab);
  return {};
}

std::vector<Block> make_blocks(const mapping::MlsMap& map, const PatchAttributes& attributes,
                               const BlockParams& params) {
  if (const std::string e = validate(params); !e.empty())
    throw std::invalid_argument("make_blocks: " + e);
  const auto bounds = map.tile_bounds();
  if (!bounds) return {};
  std::vector<std::pair<std::uint64_t, mapping::TileIndex>> order;
  map.for_each_tile([&](mapping::TileIndex t, const mapping::Tile&) {
    order.emplace_back(morton(static_cast<std::uint32_t>(t.x - bounds->min.x),
                              static_cast<std::uint32_t>(t.y - bounds->min.y)),
                       t);
  });
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Block> blocks;
  for (const auto& [code, tile] : order) {
    (void)code;
    TileMerger(map, tile, attributes, params).merge(blocks);
  }
  return blocks;
}

}  // namespace strata::viewer
