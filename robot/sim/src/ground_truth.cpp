#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/patch.hpp>
#include <strata/sim/ground_truth.hpp>
#include <vector>

namespace strata::sim {
namespace {

struct Interval {
  float bottom, top;  // world z [m]
};

constexpr float kHitStep = 1e-4f;  // solids closer than this touch [m]

// Solids along the vertical line at (x, y), unioned, sorted from the top down.
std::vector<Interval> solids_at(const RayCaster& world, float x, float y, float z_top,
                                float length) {
  const Eigen::Vector3f down(0.0f, 0.0f, -1.0f);
  const Eigen::Vector3f origin(x, y, z_top);
  struct Open {
    unsigned object;
    float top;
  };
  std::vector<Open> open;
  std::vector<Interval> out;
  for (const RayHit& hit : world.cast_all(origin, down, 0.0f, length)) {
    const float z = z_top - hit.distance;
    if (std::abs(hit.normal.z()) < 1e-6f) continue;  // grazing a vertical face
    const auto it = std::find_if(open.begin(), open.end(),
                                 [&](const Open& o) { return o.object == hit.object; });
    if (!hit.from_inside(down)) {
      if (it == open.end()) open.push_back({hit.object, z});
    } else if (it != open.end()) {
      out.push_back({z, it->top});
      open.erase(it);
    }
  }
  for (const Open& o : open) out.push_back({o.top, o.top});  // open surfaces: no underside
  std::sort(out.begin(), out.end(),
            [](const Interval& a, const Interval& b) { return a.top > b.top; });
  std::vector<Interval> merged;
  for (const Interval& s : out) {
    if (!merged.empty() && s.top >= merged.back().bottom - kHitStep) {
      merged.back().bottom = std::min(merged.back().bottom, s.bottom);
    } else {
      merged.push_back(s);
    }
  }
  return merged;
}

// Groups solids closer than `gap` (top-down order kept).
std::vector<Interval> group(const std::vector<Interval>& solids, float gap) {
  std::vector<Interval> g;
  for (const Interval& s : solids) {
    if (!g.empty() && g.back().bottom - s.top < gap) {
      g.back().bottom = std::min(g.back().bottom, s.bottom);
    } else {
      g.push_back(s);
    }
  }
  return g;
}

}  // namespace

std::string validate(const GroundTruthParams& p) {
  const std::string map_err = mapping::validate(p.map);
  if (!map_err.empty()) return map_err;
  // n^2 vertical rays a cell: 64 of them already resolve a cell to 1/8 of its side.
  if (p.samples_per_side < 1 || p.samples_per_side > 64)
    return "samples_per_side must be in [1, 64], got " + std::to_string(p.samples_per_side);
  if (!(p.variance > 0.0f)) return "variance must be > 0 m^2";
  if (p.region && p.region->isEmpty()) return "region is empty";
  return {};
}

namespace {

// What every cell computation needs.
struct CellContext {
  const RayCaster& world;
  const GroundTruthParams& params;
  float z_top, length;  // ray start height and length [m]
};

// Patches of the cell centred at `centre`, sorted by height (see ground_truth_map).
std::vector<mapping::Patch> cell_patches(const CellContext& ctx, const Eigen::Vector2d& centre) {
  const GroundTruthParams& p = ctx.params;
  const float gap = static_cast<float>(p.map.gap);
  const float vthr = static_cast<float>(p.map.vertical_threshold);
  const double res = p.map.resolution;
  const int n = p.samples_per_side;
  const std::vector<Interval> groups =
      group(solids_at(ctx.world, static_cast<float>(centre.x()), static_cast<float>(centre.y()),
                      ctx.z_top, ctx.length),
            gap);
  std::vector<mapping::Patch> patches;
  if (groups.empty()) return patches;
  // Span of the surface tops that the sample rays find within each group.
  std::vector<float> lo(groups.size()), hi(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) lo[g] = hi[g] = groups[g].top;
  for (int i = 0; i < n && n > 1; ++i) {
    for (int j = 0; j < n; ++j) {
      // Sample points spread across the cell and just beyond its edges, so that a face lying on
      // a cell boundary (a wall on the grid) shows in the cells on both sides.
      const double fx = -0.55 + 1.1 * i / (n - 1), fy = -0.55 + 1.1 * j / (n - 1);
      for (const Interval& s :
           solids_at(ctx.world, static_cast<float>(centre.x() + fx * res),
                     static_cast<float>(centre.y() + fy * res), ctx.z_top, ctx.length)) {
        for (std::size_t g = 0; g < groups.size(); ++g) {
          if (s.top <= groups[g].top + gap && s.top >= groups[g].bottom - gap) {
            lo[g] = std::min(lo[g], s.top);
            hi[g] = std::max(hi[g], s.top);
            break;
          }
        }
      }
    }
  }
  for (std::size_t g = groups.size(); g-- > 0;) {  // bottom-up: sorted by height
    mapping::Patch patch;
    patch.variance = p.variance;
    patch.count = 1;
    if (hi[g] - lo[g] > vthr) {
      patch.mean = hi[g];
      patch.depth = hi[g] - lo[g];
      patch.set_vertical(true);
    } else {
      patch.mean = groups[g].top;
    }
    if (!patches.empty() && patch.bottom() - patches.back().mean < gap) {
      // A vertical patch reached down to the group below: the two are one surface.
      const float bottom = std::min(patches.back().bottom(), patch.bottom());
      patches.back().mean = std::max(patches.back().mean, patch.mean);
      patches.back().depth = patches.back().mean - bottom;
      patches.back().set_vertical(patches.back().depth > vthr);
      continue;
    }
    patches.push_back(patch);
  }
  if (patches.size() > 255) patches.resize(255);
  return patches;
}

}  // namespace

mapping::MlsMap ground_truth_map(const RayCaster& world, const GroundTruthParams& p) {
  const std::string err = validate(p);
  if (!err.empty()) throw std::invalid_argument("ground_truth_map: " + err);
  mapping::MlsMap map(p.map);
  const Eigen::AlignedBox3d& b = world.bounds();
  if (b.isEmpty()) return map;
  const Eigen::AlignedBox2d region =
      p.region ? *p.region : Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>());
  const mapping::CellIndex c0 = map.cell_at(region.min().x(), region.min().y());
  const mapping::CellIndex c1 = map.cell_at(region.max().x(), region.max().y());
  const CellContext ctx{world, p, static_cast<float>(b.max().z() + 1.0),
                        static_cast<float>(b.max().z() - b.min().z() + 2.0)};
  const double cell_count =
      (static_cast<double>(c1.y) - c0.y + 1) * (static_cast<double>(c1.x) - c0.x + 1);
  if (cell_count > kMaxGroundTruthCells) {
    throw std::invalid_argument(
        "ground_truth_map: the region " + mapping::value_text(region.sizes().x()) + " x " +
        mapping::value_text(region.sizes().y()) + " m at " + mapping::value_text(p.map.resolution) +
        " m is " + mapping::value_text(cell_count) + " cells, more than " +
        mapping::value_text(kMaxGroundTruthCells) +
        "; take a coarser resolution or a smaller region");
  }
  const int rows = c1.y - c0.y + 1, cols = c1.x - c0.x + 1;
  // Rows in parallel into per-cell lists; the map itself is filled serially (not thread-safe).
  std::vector<std::vector<std::vector<mapping::Patch>>> cells(static_cast<std::size_t>(rows));
  tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& r) {
    for (int row = r.begin(); row != r.end(); ++row) {
      auto& out = cells[static_cast<std::size_t>(row)];
      out.resize(static_cast<std::size_t>(cols));
      for (int col = 0; col < cols; ++col) {
        out[static_cast<std::size_t>(col)] =
            cell_patches(ctx, map.cell_center({c0.x + col, c0.y + row}));
      }
    }
  });
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const auto& patches = cells[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)];
      if (patches.empty()) continue;
      map.set_patches({c0.x + col, c0.y + row}, patches.data(), static_cast<int>(patches.size()));
    }
  }
  return map;
}

}  // namespace strata::sim
