#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <strata/mapping/cell_update.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/map_range.hpp>
#include <unordered_map>

namespace strata::mapping {
namespace {

// One point ready for its cell. The sort key holds the dense cell key (touched-tile id, local
// cell) above a 21-bit quantised height, so that one radix sort groups points by cell and orders
// each cell's points from the lowest up; an insertion sort on the exact (z, var) then settles ties
// within a quantum (about 1e-5 of the scan's height range) in O(n).
struct CellPoint {
  std::uint64_t key;
  float z;
  float var;
};

constexpr int kHeightBits = 21;

std::uint32_t cell_of(const CellPoint& p) {
  return static_cast<std::uint32_t>(p.key >> kHeightBits);
}

// LSD radix sort on the low `bits` bits of the key, 11 bits a pass. All digit histograms are
// counted in one read; passes whose digit is the same for every point are skipped.
void radix_sort(std::vector<CellPoint>& v, std::vector<CellPoint>& tmp, int bits) {
  constexpr int kDigit = 11;
  constexpr std::uint32_t kBuckets = 1u << kDigit;
  const int passes = (bits + kDigit - 1) / kDigit;
  std::vector<std::uint32_t> count(static_cast<std::size_t>(passes) * kBuckets, 0);
  for (const CellPoint& p : v) {
    for (int k = 0; k < passes; ++k) {
      ++count[static_cast<std::size_t>(k) * kBuckets + ((p.key >> (k * kDigit)) & (kBuckets - 1))];
    }
  }
  tmp.resize(v.size());
  for (int k = 0; k < passes; ++k) {
    std::uint32_t* c = &count[static_cast<std::size_t>(k) * kBuckets];
    if (*std::max_element(c, c + kBuckets) == v.size()) continue;  // one digit value: no-op
    std::uint32_t sum = 0;
    for (std::uint32_t b = 0; b < kBuckets; ++b) {
      const std::uint32_t n = c[b];
      c[b] = sum;
      sum += n;
    }
    const int shift = k * kDigit;
    for (const CellPoint& p : v) tmp[c[(p.key >> shift) & (kBuckets - 1)]++] = p;
    v.swap(tmp);
  }
}

// Exact order of a cell's points; ties broken by variance so that equal sets of points give
// bit-identical patches whatever their order.
bool lower(const CellPoint& a, const CellPoint& b) {
  return a.z < b.z || (a.z == b.z && a.var < b.var);
}

void insertion_sort(CellPoint* first, CellPoint* last) {
  for (CellPoint* i = first + 1; i < last; ++i) {
    const CellPoint v = *i;
    CellPoint* j = i;
    for (; j > first && lower(v, *(j - 1)); --j) *j = *(j - 1);
    *j = v;
  }
}

std::string point_text(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

}  // namespace

std::string validate(const InsertParams& p) {
  if (!(p.min_range >= 0.0) || !std::isfinite(p.min_range)) {
    return "min_range must be >= 0 m, got " + std::to_string(p.min_range);
  }
  if (!(p.max_range > p.min_range)) {
    return "max_range must exceed min_range, got " + std::to_string(p.max_range);
  }
  if (!(p.max_abs_coordinate > 0.0)) return "max_abs_coordinate must be > 0 m";
  if (!(p.noise.sigma_range > 0.0) || !std::isfinite(p.noise.sigma_range)) {
    return "noise.sigma_range must be > 0 m, got " + std::to_string(p.noise.sigma_range);
  }
  if (!(p.noise.sigma_angle >= 0.0) || !std::isfinite(p.noise.sigma_angle)) {
    return "noise.sigma_angle must be >= 0 rad, got " + std::to_string(p.noise.sigma_angle);
  }
  return {};
}

InsertStats insert_scan(MlsMap& map, const data::Scan& scan, const InsertParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("insert_scan: " + problem);
  if (!scan.T_world_sensor.matrix().allFinite()) {
    throw std::invalid_argument("insert_scan: sensor pose is not finite");
  }
  InsertStats stats;
  stats.delta.base_revision = stats.delta.revision = map.revision();
  if (scan.points.empty()) return stats;

  // Pass 1: filter, transform, find each point's tile; nothing touches the map until all points
  // passed, so a rejected scan leaves it as it was.
  const Eigen::Matrix3f R = scan.T_world_sensor.linear().cast<float>();
  const Eigen::Vector3f t = scan.T_world_sensor.translation().cast<float>();
  const float min_r2 = static_cast<float>(params.min_range * params.min_range);
  const float max_r2 = static_cast<float>(params.max_range * params.max_range);
  const float limit = static_cast<float>(params.max_abs_coordinate);
  // Beyond the map's range the cell index is undefined: x and y obey the smaller limit.
  const double xy_limit_m = std::min(params.max_abs_coordinate, max_coordinate(map));
  const float xy_limit = static_cast<float>(xy_limit_m);
  const float inv_res = static_cast<float>(1.0 / map.resolution());
  const int log2 = map.tile_log2();
  const std::int32_t mask = (1 << log2) - 1;
  const float var_range = static_cast<float>(params.noise.sigma_range * params.noise.sigma_range);
  const float var_angle = static_cast<float>(params.noise.sigma_angle * params.noise.sigma_angle);

  std::vector<CellPoint> points;
  points.reserve(scan.points.size());
  std::vector<TileIndex> touched_tiles;
  std::unordered_map<std::uint64_t, std::uint32_t> tile_ids;
  float z_min = INFINITY, z_max = -INFINITY;
  std::uint64_t last_key = 0;
  bool have_last = false;  // every key value is a valid tile, (-1, -1) is all ones
  std::uint32_t last_id = 0;

  for (const Eigen::Vector3f& p : scan.points) {
    if (!p.allFinite()) {
      ++stats.dropped_nonfinite;
      continue;
    }
    const float r2 = p.squaredNorm();
    if (r2 < min_r2 || r2 >= max_r2) {
      ++stats.dropped_range;
      continue;
    }
    const Eigen::Vector3f w = R * p + t;
    if (!(std::abs(w.x()) <= xy_limit && std::abs(w.y()) <= xy_limit && std::abs(w.z()) <= limit)) {
      const bool map_range = std::abs(w.z()) <= limit;  // then x or y broke the map's range
      throw std::invalid_argument(
          "insert_scan: point " + point_text(w.cast<double>()) + " lies beyond " +
          std::to_string(map_range ? xy_limit_m : params.max_abs_coordinate) + " m of the origin" +
          (map_range && xy_limit_m < params.max_abs_coordinate ? " (the map's range)" : ""));
    }
    const auto cx = static_cast<std::int32_t>(std::floor(w.x() * inv_res));
    const auto cy = static_cast<std::int32_t>(std::floor(w.y() * inv_res));
    const TileIndex ti{cx >> log2, cy >> log2};
    const std::uint64_t key = tile_key(ti);
    if (!have_last || key != last_key) {
      have_last = true;
      const auto [it, inserted] =
          tile_ids.try_emplace(key, static_cast<std::uint32_t>(touched_tiles.size()));
      if (inserted) touched_tiles.push_back(ti);
      last_key = key;
      last_id = it->second;
    }
    const std::uint32_t local = static_cast<std::uint32_t>(((cy & mask) << log2) | (cx & mask));
    points.push_back({(last_id << (2 * log2)) | local, w.z(), var_range + var_angle * r2});
    z_min = std::min(z_min, w.z());
    z_max = std::max(z_max, w.z());
  }
  if (touched_tiles.size() >= (std::size_t{1} << (32 - 2 * log2))) {
    throw std::invalid_argument("insert_scan: scan spans too many tiles (" +
                                std::to_string(touched_tiles.size()) + ")");
  }

  // Pass 2: group by cell, lowest point first within a cell.
  const float z_scale =
      static_cast<float>((1u << kHeightBits) - 1) / std::max(z_max - z_min, 1e-6f);
  for (CellPoint& p : points) {
    const auto zq = static_cast<std::uint64_t>((p.z - z_min) * z_scale);
    p.key = (p.key << kHeightBits) | std::min<std::uint64_t>(zq, (1u << kHeightBits) - 1);
  }
  int cell_bits = 2 * log2;
  while ((std::size_t{1} << (cell_bits - 2 * log2)) < touched_tiles.size()) ++cell_bits;
  std::vector<CellPoint> tmp;
  radix_sort(points, tmp, cell_bits + kHeightBits);

  std::vector<Tile*> tiles(touched_tiles.size());
  for (std::size_t i = 0; i < touched_tiles.size(); ++i) tiles[i] = &map.tile(touched_tiles[i]);

  // Pass 3: one read-modify-write of each touched cell.
  const MlsParams& mp = map.params();
  std::vector<Patch> cell, old;
  cell.reserve(16);
  float min_h = INFINITY, max_h = -INFINITY;
  for (std::size_t begin = 0; begin < points.size();) {
    const std::uint32_t key = cell_of(points[begin]);
    std::size_t end = begin + 1;
    while (end < points.size() && cell_of(points[end]) == key) ++end;
    insertion_sort(points.data() + begin, points.data() + end);

    Tile& tile = *tiles[key >> (2 * log2)];
    const int local = static_cast<int>(key & ((1u << (2 * log2)) - 1));
    const PatchRange existing = tile.patches(local);
    cell.assign(existing.begin(), existing.end());
    if (params.record_delta) old = cell;
    for (std::size_t i = begin; i < end; ++i) {
      if (insert_height(cell, points[i].z, points[i].var, mp, points[i].z < t.z())) {
        ++stats.inserted;
      } else {
        ++stats.dropped_cell_full;
      }
    }
    tile.set_patches(local, cell.data(), static_cast<int>(cell.size()));
    min_h = std::min(min_h, cell.front().bottom());
    max_h = std::max(max_h, cell.back().mean);
    if (params.record_delta) {
      const TileIndex ti = touched_tiles[key >> (2 * log2)];
      stats.delta.add_cell(
          {ti.x * (1 << log2) + (local & mask), ti.y * (1 << log2) + (local >> log2)}, old.data(),
          static_cast<int>(old.size()), cell.data(), static_cast<int>(cell.size()),
          static_cast<float>(mp.gap));
    }
    begin = end;
  }
  map.note_heights(min_h, max_h);
  if (!points.empty()) {
    stats.delta.revision = map.raise_revision();
    stats.delta.full = !params.record_delta;  // changed without saying where
  }
  return stats;
}

}  // namespace strata::mapping
