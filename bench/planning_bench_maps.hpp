#pragma once
// The maps of the planning benchmark and the simulated scans that change them.

#include <cmath>
#include <random>
#include <strata/data/scan.hpp>
#include <strata/data/tilt_scan_pattern.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/raycast.hpp>
#include <vector>

namespace strata::bench {

inline mapping::Patch patch_at(float z) {
  mapping::Patch p;
  p.mean = z;
  p.variance = 1e-4f;
  p.count = 10;
  return p;
}

/// Gentle hills, a grid of box obstacles and a bridge: 450 x 450 cells of 0.1 m (206,500
/// patches), multi-level under the bridge deck.
inline mapping::MlsMap synthetic_terrain() {
  mapping::MlsMap map;
  for (int x = 0; x < 450; ++x) {
    for (int y = 0; y < 450; ++y) {
      const double wx = x * 0.1, wy = y * 0.1;
      const float ground = static_cast<float>(0.4 * std::sin(wx / 6.0) * std::cos(wy / 7.0));
      std::vector<mapping::Patch> cell{patch_at(ground)};
      const bool box = (x % 60 >= 20 && x % 60 < 28) && (y % 60 >= 30 && y % 60 < 38);
      if (box) {
        cell[0].depth = 1.0f;
        cell[0].mean = ground + 1.0f;
        cell[0].set_vertical(true);
      }
      if (y >= 200 && y < 220 && x >= 100 && x < 300) cell.push_back(patch_at(ground + 2.5f));
      map.set_patches({x, y}, cell.data(), static_cast<int>(cell.size()));
    }
  }
  return map;
}

/// A scan of the map itself: the paper's tilting-laser pattern (58,644 beams, 30 m) cast into the
/// MLS from `sensor` [m], each first hit returned with 1 cm of range noise; a hit on a horizontal
/// patch lies on its top (the ray caster treats it as a 5 cm slab, whose sides are no surface).
/// Inserted, it updates the patches it hits the way a real scan of that surface would.
inline data::Scan scan_of_map(const mapping::MlsMap& map, const Eigen::Vector3d& sensor,
                              std::uint32_t seed) {
  static const std::vector<Eigen::Vector3f> dirs =
      data::tilt_scan_directions(data::TiltScanPattern{});
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  data::Scan scan;
  scan.T_world_sensor.translation() = sensor;
  mapping::RaycastParams rp;
  rp.count_unknown = false;
  for (const Eigen::Vector3f& d : dirs) {
    const mapping::RaycastResult r = mapping::raycast(map, sensor, d.cast<double>(), rp);
    if (!r.hit) continue;
    Eigen::Vector3f p = d * static_cast<float>(r.hit->distance);
    const mapping::Patch& hit = map.patches(r.hit->cell)[r.hit->patch];
    if (!hit.is_vertical()) p.z() = hit.mean - static_cast<float>(sensor.z());
    scan.points.push_back(p + d * noise(rng));
  }
  return scan;
}

}  // namespace strata::bench
