#include <algorithm>
#include <cmath>
#include <limits>
#include <strata/mapping/cell_update.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/mapping/patch_math.hpp>

namespace strata::mapping {
namespace {

// Distance from z to the span [bottom, top]; 0 inside.
float span_distance(const Patch& p, float z) {
  if (z > p.mean) return z - p.mean;
  const float b = p.bottom();
  return z < b ? b - z : 0.0f;
}

void fuse(Patch& p, float z, float var_m) {
  const Gaussian1 g = kalman_update(p.mean, p.variance, z, var_m);
  p.mean = static_cast<float>(g.mean);
  p.variance = static_cast<float>(g.variance);
}

void update_horizontal(Patch& p, float z, float var_m, const MlsParams& params) {
  const float dz = z - p.mean;
  const float gate2 = 9.0f * (p.variance + var_m);  // (3 sigma)^2
  if (dz * dz <= gate2) {
    const float bottom = p.bottom();
    fuse(p, z, var_m);
    p.depth = std::max(0.0f, p.mean - bottom);
    return;
  }
  const float top = std::max(p.mean, z);
  const float bottom = std::min(p.bottom(), z);
  if (top - bottom > static_cast<float>(params.vertical_threshold)) {
    p.set_vertical(true);
    if (z > p.mean) {
      p.mean = z;
      p.variance = var_m;
    }
    p.depth = p.mean - bottom;
    return;
  }
  // Still horizontal: inflate the measurement variance so that z sits on the 3-sigma gate.
  fuse(p, z, dz * dz / 9.0f - p.variance);
  p.depth = std::max(0.0f, p.mean - bottom);
}

void update_vertical(Patch& p, float z, float var_m) {
  const float bottom = p.bottom();
  if (z > p.mean) {
    p.mean = z;
    p.variance = var_m;
    p.depth = z - bottom;
  } else if (z < bottom) {
    p.depth = p.mean - z;
  } else {
    const float dz = z - p.mean;
    if (dz * dz <= 9.0f * (p.variance + var_m)) {
      fuse(p, z, var_m);
      p.depth = std::max(0.0f, p.mean - bottom);
    }
  }
}

bool within_gap(const Patch& lower, const Patch& upper, float gap) {
  return upper.bottom() - lower.mean <= gap;
}

}  // namespace

Patch merge_patches(const Patch& lower, const Patch& upper, const MlsParams& params) {
  Patch m = upper;
  const float bottom = std::min(lower.bottom(), upper.bottom());
  m.depth = m.mean - bottom;
  m.set_vertical(lower.is_vertical() || upper.is_vertical() ||
                 m.depth > static_cast<float>(params.vertical_threshold));
  m.add_count(lower.count);
  return m;
}

bool insert_height(std::vector<Patch>& patches, float z, float var_m, const MlsParams& params,
                   bool from_above) {
  const float gap = static_cast<float>(params.gap);
  int best = -1;
  float best_distance = std::numeric_limits<float>::infinity();
  for (int i = 0; i < static_cast<int>(patches.size()); ++i) {
    const float d = span_distance(patches[static_cast<std::size_t>(i)], z);
    if (d <= gap && d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  if (best < 0) {
    if (static_cast<int>(patches.size()) >= kMaxPatchesPerCell) return false;
    Patch p;
    p.mean = z;
    p.variance = var_m;
    p.count = 1;
    p.set_top_seen_from_below(!from_above);
    const auto at = std::upper_bound(patches.begin(), patches.end(), z,
                                     [](float v, const Patch& q) { return v < q.mean; });
    patches.insert(at, p);
    return true;
  }
  auto i = static_cast<std::size_t>(best);
  Patch& p = patches[i];
  const float top_before = p.mean;
  if (p.is_vertical()) {
    update_vertical(p, z, var_m);
  } else {
    update_horizontal(p, z, var_m, params);
  }
  p.add_count(1);
  if (from_above && z >= p.mean - kLevelTops) {
    p.set_top_seen_from_below(false);
  } else if (!from_above && z > top_before + kLevelTops) {
    p.set_top_seen_from_below(true);
  }
  // The widened patch may now reach its neighbours; merge until spans are gap apart again.
  while (i + 1 < patches.size() && within_gap(patches[i], patches[i + 1], gap)) {
    patches[i] = merge_patches(patches[i], patches[i + 1], params);
    patches.erase(patches.begin() + static_cast<std::ptrdiff_t>(i + 1));
  }
  while (i > 0 && within_gap(patches[i - 1], patches[i], gap)) {
    patches[i - 1] = merge_patches(patches[i - 1], patches[i], params);
    patches.erase(patches.begin() + static_cast<std::ptrdiff_t>(i));
    --i;
  }
  return true;
}

}  // namespace strata::mapping
