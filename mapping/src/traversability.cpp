#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <strata/mapping/parallel_for.hpp>
#include <strata/mapping/patch_index.hpp>
#include <strata/mapping/traversability.hpp>

namespace strata::mapping {
namespace {

constexpr std::uint8_t kFar = 255;  // farther from the touched cells than any window
// Rings of neighbours a base value reads: a vertical patch's neighbours must stand level too.
constexpr int kBaseReach = 2;

std::uint64_t cell_key(CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
         static_cast<std::uint32_t>(c.y);
}

// Whether the neighbour of `from` in `cell` (flat index n, or kNeighbourNotIndexed) stands level
// itself: all 8 of its neighbours exist and lie within max_step of its top.
bool stands_level(const MlsMap& map, const PatchIndex& index, std::int32_t n, const Patch& from,
                  CellIndex cell, double max_step) {
  PatchRef ref;
  if (n == kNeighbourNotIndexed) {
    ref = {cell, *neighbour_in(map, from, cell)};
  } else {
    ref = index.refs[static_cast<std::size_t>(n)];
  }
  const float top = map.patches(ref.cell)[ref.index].mean;
  for (const std::optional<PatchRef>& m : neighbours8(map, ref)) {
    if (!m || std::abs(map.patches(m->cell)[m->index].mean - top) > max_step) return false;
  }
  return true;
}

// Less than the robot's height of free space between patch i of `cell` and the next one up.
bool lacks_headroom(const PatchRange& cell, int i, double robot_height) {
  return i + 1 < cell.size() &&
         cell[i + 1].bottom() - cell[i].mean < static_cast<float>(robot_height);
}

// t_s * t_r * t_o of one patch (DESIGN.md section 3, steps 1-5).
float base_value(const MlsMap& map, const PatchIndex& index, std::size_t i,
                 const TraversabilityParams& p) {
  const PatchRef ref = index.refs[i];
  const PatchRange cell = map.patches(ref.cell);
  const Patch& patch = cell[ref.index];
  // A vertical patch is judged by its top like any other (DESIGN.md 3): where the top is level
  // with all 8 neighbours (a deck or landing resting on a wall or abutment) the rules below pass
  // it; a wall, pole or step face fails them, its neighbours on either side lying far below.
  // Clearance: the robot must fit under the next surface up in the cell (a table, a bridge deck).
  if (lacks_headroom(cell, ref.index, p.robot_height)) return 0.0f;
  const double r = map.resolution();
  double dz[8];
  for (std::size_t k = 0; k < 8; ++k) {
    const std::int32_t n = index.neighbours[i][k];
    if (n == kNoNeighbour) return 0.0f;  // fewer than 8 neighbours: keeps robots off abysm edges
    PatchRef nr;
    if (n == kNeighbourNotIndexed) {
      nr.cell = {ref.cell.x + kNeighbourOffsets[k][0], ref.cell.y + kNeighbourOffsets[k][1]};
      nr.index = *neighbour_in(map, patch, nr.cell);
    } else {
      nr = index.refs[static_cast<std::size_t>(n)];
    }
    const PatchRange ncell = map.patches(nr.cell);
    const float top = ncell[nr.index].mean;
    dz[k] = static_cast<double>(top) - static_cast<double>(patch.mean);
    if (dz[k] * dz[k] > p.max_step * p.max_step) return 0.0f;  // step: positive or negative
    // Nor where the robot would not fit under the next surface up beside it: a wall zeroes the
    // patch beside it through the rules above, and obstacle growing (K) counts on that first
    // ring; a low ceiling (a ramp's underside sloping down to the road) gets it here. Without it
    // a robot passed a ramp's underside 0.2 m closer than its radius and hit it.
    if (lacks_headroom(ncell, nr.index, p.robot_height)) return 0.0f;
  }
  if (patch.is_vertical()) {
    // Its top is a surface only where that surface goes on level around it: a landing between a
    // ramp and a deck. Where a neighbour stands next to unknown ground or a drop (the unseen
    // inside of a wall under a ceiling, a step's face spilling into the next cell) it stays a
    // wall, and the margin the robot keeps from the edge starts at it.
    for (std::size_t k = 0; k < 8; ++k) {
      const CellIndex c{ref.cell.x + kNeighbourOffsets[k][0], ref.cell.y + kNeighbourOffsets[k][1]};
      if (!stands_level(map, index, index.neighbours[i][k], patch, c, p.max_step)) return 0.0f;
    }
  }
  // Least-squares plane z = a x + b y + c through the patch and its 8 neighbours, heights relative
  // to the patch. With all 8 present the normal equations are diagonal: sum x = sum y = sum xy = 0,
  // sum x^2 = sum y^2 = 6 r^2.
  double sxz = 0.0, syz = 0.0, sz = 0.0;
  for (std::size_t k = 0; k < 8; ++k) {
    sxz += kNeighbourOffsets[k][0] * r * dz[k];
    syz += kNeighbourOffsets[k][1] * r * dz[k];
    sz += dz[k];
  }
  const double a = sxz / (6.0 * r * r), b = syz / (6.0 * r * r), c = sz / 9.0;
  double sq = c * c;  // the patch itself, at (0, 0, 0)
  for (std::size_t k = 0; k < 8; ++k) {
    const double e =
        dz[k] - (a * kNeighbourOffsets[k][0] * r + b * kNeighbourOffsets[k][1] * r + c);
    sq += e * e;
  }
  const double slope = std::atan(std::hypot(a, b));  // angle of the normal to the vertical
  const double roughness = sq / 9.0;
  const double ts = std::max(0.0, 1.0 - slope / p.max_slope);
  const double tr = std::max(0.0, 1.0 - roughness / p.max_roughness);
  return static_cast<float>(ts * tr);
}

struct Kernel {
  float centre, edge, diagonal;
};

Kernel make_kernel(double sigma) {
  return {1.0f, static_cast<float>(std::exp(-1.0 / (2.0 * sigma * sigma))),
          static_cast<float>(std::exp(-2.0 / (2.0 * sigma * sigma)))};
}

// One propagation pass at patch i (step 6): obstacle growing, else a Gaussian 3 x 3 average in
// which a missing neighbour counts 0.5.
float propagate(const std::vector<float>& prev, const PatchIndex& index, std::size_t i,
                const Kernel& w) {
  const float own = prev[i];
  if (own == 0.0f) return 0.0f;
  float sum = w.centre * own, weight = w.centre;
  for (std::size_t k = 0; k < 8; ++k) {
    const std::int32_t n = index.neighbours[i][k];
    assert(n != kNeighbourNotIndexed);
    const float v = n < 0 ? 0.5f : prev[static_cast<std::size_t>(n)];
    if (v == 0.0f) return 0.0f;
    const float wk = (k % 2 == 0) ? w.edge : w.diagonal;  // even k: edge neighbour
    sum += wk * v;
    weight += wk;
  }
  return sum / weight;
}

// Computes base values where dist <= kBaseReach and propagated values where dist <= kBaseReach +
// K, reading the stored base elsewhere, and writes them into the layer (DESIGN.md section 3,
// incremental form).
void compute_region(TraversabilityMap& layer, const MlsMap& map, const PatchIndex& index,
                    const std::vector<std::uint8_t>& dist, const TraversabilityParams& p) {
  const int K = propagation_iterations(p, map.resolution());
  const std::size_t n = index.size();
  std::vector<float> prev(n), next(n);
  const auto old_base = [&](std::size_t i) {
    const auto v = layer.base(index.refs[i]);
    return v ? *v : 0.0f;
  };
  parallel_for(n, [&](std::size_t i) {
    prev[i] = dist[i] <= kBaseReach ? base_value(map, index, i, p) : old_base(i);
  });
  const std::vector<float> base = prev;
  const Kernel w = make_kernel(p.kernel_sigma);
  const int window = kBaseReach + 2 * K;
  for (int j = 1; j <= K; ++j) {
    parallel_for(n, [&](std::size_t i) {
      next[i] = dist[i] <= window - j ? propagate(prev, index, i, w) : prev[i];
    });
    prev.swap(next);
  }

  const int cells = 1 << (2 * map.tile_log2());
  for (std::size_t s = 0; s < index.tiles.size(); ++s) {
    TraversabilityMap::TileLayer fresh;
    fresh.first = index.cell_first[s];
    const std::size_t count = fresh.first.back();
    fresh.base.resize(count);
    fresh.value.resize(count);
    const std::uint64_t key = tile_key(index.tiles[s]);
    const auto old = layer.tiles.find(key);
    for (std::size_t c = 0; c < static_cast<std::size_t>(cells); ++c) {
      for (std::uint32_t k = fresh.first[c]; k < fresh.first[c + 1]; ++k) {
        const std::size_t i = index.tile_start[s] + k;
        const bool recomputed = dist[i] <= kBaseReach + K;
        if (recomputed || old == layer.tiles.end()) {
          fresh.base[k] = base[i];
          fresh.value[k] = prev[i];
        } else {  // untouched cell: same patches as before, keep its values
          const auto& prior = old->second;
          if (prior.first[c + 1] - prior.first[c] != fresh.first[c + 1] - fresh.first[c]) {
            throw std::logic_error(
                "update_traversability: the layer does not match the map outside the touched "
                "cells; recompute it with compute_traversability");
          }
          const std::uint32_t o = prior.first[c] + (k - fresh.first[c]);
          fresh.base[k] = prior.base[o];
          fresh.value[k] = prior.value[o];
        }
      }
    }
    if (count == 0) {
      layer.tiles.erase(key);
    } else {
      layer.tiles[key] = std::move(fresh);
    }
  }
}

}  // namespace

std::string validate(const TraversabilityParams& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.max_slope) || p.max_slope > M_PI / 2) return "max_slope must be in (0, pi/2] rad";
  if (!positive(p.max_roughness)) return "max_roughness must be > 0 m^2";
  if (!positive(p.max_step)) return "max_step must be > 0 m";
  if (!(p.robot_height >= 0.0) || !std::isfinite(p.robot_height))
    return "robot_height must be >= 0 m";
  if (!(p.robot_radius >= 0.0) || !std::isfinite(p.robot_radius))
    return "robot_radius must be >= 0 m";
  if (!positive(p.kernel_sigma)) return "kernel_sigma must be > 0 cells";
  if (p.iterations < -1 || p.iterations > 50) return "iterations must be -1 (automatic) or 0..50";
  return {};
}

int change_reach(const TraversabilityParams& p, double resolution) {
  return kBaseReach + propagation_iterations(p, resolution);
}

int propagation_iterations(const TraversabilityParams& p, double resolution) {
  if (p.iterations >= 0) return p.iterations;
  const double rings = std::ceil((p.robot_radius - 0.5 * resolution) / resolution - 1e-9) - 1.0;
  return static_cast<int>(std::clamp(rings, 0.0, 50.0));
}

const TraversabilityMap::TileLayer* TraversabilityMap::slot(PatchRef ref, std::uint32_t& k) const {
  const auto it = tiles.find(tile_key({ref.cell.x >> tile_log2, ref.cell.y >> tile_log2}));
  if (it == tiles.end() || ref.index < 0) return nullptr;
  const std::int32_t mask = (1 << tile_log2) - 1;
  const auto local =
      static_cast<std::size_t>(((ref.cell.y & mask) << tile_log2) | (ref.cell.x & mask));
  k = it->second.first[local] + static_cast<std::uint32_t>(ref.index);
  return k < it->second.first[local + 1] ? &it->second : nullptr;
}

std::optional<float> TraversabilityMap::value(PatchRef ref) const {
  std::uint32_t k = 0;
  const TileLayer* t = slot(ref, k);
  return t ? std::optional<float>(t->value[k]) : std::nullopt;
}

std::optional<float> TraversabilityMap::base(PatchRef ref) const {
  std::uint32_t k = 0;
  const TileLayer* t = slot(ref, k);
  return t ? std::optional<float>(t->base[k]) : std::nullopt;
}

std::size_t TraversabilityMap::size() const {
  std::size_t n = 0;
  for (const auto& [key, t] : tiles) n += t.value.size();
  return n;
}

bool TraversabilityMap::operator==(const TraversabilityMap& o) const {
  if (tile_log2 != o.tile_log2 || tiles.size() != o.tiles.size()) return false;
  for (const auto& [key, t] : tiles) {
    const auto it = o.tiles.find(key);
    if (it == o.tiles.end() || it->second.first != t.first || it->second.base != t.base ||
        it->second.value != t.value) {
      return false;
    }
  }
  return true;
}

TraversabilityMap compute_traversability(const MlsMap& map, const TraversabilityParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("compute_traversability: " + problem);
  TraversabilityMap layer;
  layer.tile_log2 = map.tile_log2();
  layer.revision = map.revision();
  const PatchIndex index = build_patch_index(map);
  compute_region(layer, map, index, std::vector<std::uint8_t>(index.size(), 0), params);
  return layer;
}

void update_traversability(TraversabilityMap& layer, const MlsMap& map,
                           const std::vector<CellIndex>& touched,
                           const TraversabilityParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("update_traversability: " + problem);
  if (layer.tile_log2 != map.tile_log2()) {
    throw std::invalid_argument("update_traversability: layer and map have different tile sizes");
  }
  layer.revision = map.revision();
  if (touched.empty()) return;
  const int K = propagation_iterations(params, map.resolution());
  const int window = kBaseReach + 2 * K;
  // Chebyshev distance to the touched cells, up to the window.
  std::unordered_map<std::uint64_t, std::uint8_t> dist;
  std::vector<TileIndex> tiles;
  const int log2 = map.tile_log2();
  for (const CellIndex c : touched) {
    for (int dy = -window; dy <= window; ++dy) {
      for (int dx = -window; dx <= window; ++dx) {
        const auto d = static_cast<std::uint8_t>(std::max(std::abs(dx), std::abs(dy)));
        auto [it, inserted] = dist.try_emplace(cell_key({c.x + dx, c.y + dy}), d);
        if (!inserted) it->second = std::min(it->second, d);
      }
    }
    // Tiles of every cell within window + 1, so that all neighbours of computed cells are indexed.
    for (int ty = (c.y - window - 1) >> log2; ty <= (c.y + window + 1) >> log2; ++ty) {
      for (int tx = (c.x - window - 1) >> log2; tx <= (c.x + window + 1) >> log2; ++tx) {
        tiles.push_back({tx, ty});
      }
    }
  }
  std::sort(tiles.begin(), tiles.end(),
            [](TileIndex a, TileIndex b) { return tile_key(a) < tile_key(b); });
  tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
  tiles.erase(
      std::remove_if(tiles.begin(), tiles.end(), [&](TileIndex t) { return !map.find_tile(t); }),
      tiles.end());
  const PatchIndex index = build_patch_index(map, tiles);
  std::vector<std::uint8_t> d(index.size(), kFar);
  for (std::size_t i = 0; i < index.size(); ++i) {
    const auto it = dist.find(cell_key(index.refs[i].cell));
    if (it != dist.end()) d[i] = it->second;
  }
  compute_region(layer, map, index, d, params);
}

void update_traversability(TraversabilityMap& layer, const MlsMap& map, const MapDelta& delta,
                           const TraversabilityParams& params) {
  if (!delta.follows(layer.revision) || delta.revision != map.revision() ||
      layer.tile_log2 != map.tile_log2()) {
    layer = compute_traversability(map, params);
    return;
  }
  update_traversability(layer, map, delta.cells, params);
}

}  // namespace strata::mapping
