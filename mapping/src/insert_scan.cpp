#include <strata/mapping/cell_update.hpp>
#include <strata/mapping/insert_scan.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace strata::mapping {
namespace {

// One point ready for its cell: a dense key (touched-tile id, local cell), height and variance.
struct CellPoint {
  std::uint32_t key;
  float z;
  float var;
};

// LSD radix sort on the key, `bits` significant bits, 11 bits a pass. Stable, O(n) a pass.
void radix_sort(std::vector<CellPoint>& v, std::vector<CellPoint>& tmp, int bits) {
  constexpr int kDigit = 11;
  constexpr std::uint32_t kBuckets = 1u << kDigit;
  tmp.resize(v.size());
  std::array<std::uint32_t, kBuckets> count{};
  for (int shift = 0; shift < bits; shift += kDigit) {
    count.fill(0);
    for (const CellPoint& p : v) ++count[(p.key >> shift) & (kBuckets - 1)];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : count) {
      const std::uint32_t n = c;
      c = sum;
      sum += n;
    }
    for (const CellPoint& p : v) tmp[count[(p.key >> shift) & (kBuckets - 1)]++] = p;
    v.swap(tmp);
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
  if (scan.points.empty()) return stats;

  // Pass 1: filter, transform, find each point's tile; nothing touches the map until all points
  // passed, so a rejected scan leaves it as it was.
  const Eigen::Matrix3f R = scan.T_world_sensor.linear().cast<float>();
  const Eigen::Vector3f t = scan.T_world_sensor.translation().cast<float>();
  const float min_r2 = static_cast<float>(params.min_range * params.min_range);
  const float max_r2 = static_cast<float>(params.max_range * params.max_range);
  const float limit = static_cast<float>(params.max_abs_coordinate);
  const float inv_res = static_cast<float>(1.0 / map.resolution());
  const int log2 = map.tile_log2();
  const std::int32_t mask = (1 << log2) - 1;
  const float var_range = static_cast<float>(params.noise.sigma_range * params.noise.sigma_range);
  const float var_angle = static_cast<float>(params.noise.sigma_angle * params.noise.sigma_angle);

  std::vector<CellPoint> points;
  points.reserve(scan.points.size());
  std::vector<TileIndex> touched_tiles;
  std::unordered_map<std::uint64_t, std::uint32_t> tile_ids;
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
    if (!(std::abs(w.x()) <= limit && std::abs(w.y()) <= limit && std::abs(w.z()) <= limit)) {
      throw std::invalid_argument("insert_scan: point " + point_text(w.cast<double>()) +
                                  " lies beyond " + std::to_string(params.max_abs_coordinate) +
                                  " m of the origin");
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
  }
  if (touched_tiles.size() >= (std::size_t{1} << (32 - 2 * log2))) {
    throw std::invalid_argument("insert_scan: scan spans too many tiles (" +
                                std::to_string(touched_tiles.size()) + ")");
  }

  // Pass 2: group by cell (radix sort on the dense key), lowest point first within a cell.
  int bits = 2 * log2;
  while ((std::size_t{1} << (bits - 2 * log2)) < touched_tiles.size()) ++bits;
  std::vector<CellPoint> tmp;
  radix_sort(points, tmp, bits);

  std::vector<Tile*> tiles(touched_tiles.size());
  for (std::size_t i = 0; i < touched_tiles.size(); ++i) tiles[i] = &map.tile(touched_tiles[i]);

  // Pass 3: one read-modify-write of each touched cell.
  const MlsParams& mp = map.params();
  std::vector<Patch> cell;
  cell.reserve(16);
  float min_h = INFINITY, max_h = -INFINITY;
  for (std::size_t begin = 0; begin < points.size();) {
    const std::uint32_t key = points[begin].key;
    std::size_t end = begin + 1;
    while (end < points.size() && points[end].key == key) ++end;
    // Ties broken by variance, so that equal sets of points give bit-identical patches.
    auto by_height = [](const CellPoint& a, const CellPoint& b) {
      return a.z < b.z || (a.z == b.z && a.var < b.var);
    };
    std::sort(points.begin() + static_cast<std::ptrdiff_t>(begin),
              points.begin() + static_cast<std::ptrdiff_t>(end), by_height);

    Tile& tile = *tiles[key >> (2 * log2)];
    const int local = static_cast<int>(key & ((1u << (2 * log2)) - 1));
    const PatchRange existing = tile.patches(local);
    cell.assign(existing.begin(), existing.end());
    for (std::size_t i = begin; i < end; ++i) {
      if (insert_height(cell, points[i].z, points[i].var, mp)) {
        ++stats.inserted;
      } else {
        ++stats.dropped_cell_full;
      }
    }
    tile.set_patches(local, cell.data(), static_cast<int>(cell.size()));
    min_h = std::min(min_h, cell.front().bottom());
    max_h = std::max(max_h, cell.back().mean);
    if (params.record_touched_cells) {
      const TileIndex ti = touched_tiles[key >> (2 * log2)];
      stats.touched_cells.push_back({ti.x * (1 << log2) + (local & mask), ti.y * (1 << log2) + (local >> log2)});
    }
    begin = end;
  }
  map.note_heights(min_h, max_h);
  return stats;
}

}  // namespace strata::mapping
