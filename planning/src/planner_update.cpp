// MlsPlanner::update: the patch graph and the roadmap follow map deltas (DESIGN.md 2).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <strata/planning/mls_planner.hpp>

#include "cell_mask.hpp"
#include "planner_impl.hpp"

namespace strata::planning {

using detail::read_state;
using detail::SurfaceState;

namespace {

// Changes smaller than these leave the roadmap's verdicts and weights as they are: a rescan of
// known ground moves tops by millimetres. Weights only guide the roadmap search; every path a
// query returns is validated and costed on the current map.
constexpr float kRoadmapTraversabilityChange = 0.02f;
constexpr float kRoadmapHeightChange = 0.02f;  // [m]
// Noted changed cells (with repeats) beyond which the roadmap is told without waiting for a
// query: a few scans' worth on the campus.
constexpr std::size_t kMaxNotedChanges = std::size_t{1} << 20;

}  // namespace

void MlsPlanner::Impl::note_roadmap_changes(const std::vector<CellChange>& changes) {
  for (const CellChange& c : changes) {
    if (c.traversability > kRoadmapTraversabilityChange || c.height > kRoadmapHeightChange)
      roadmap_changes.push_back(c.cell);
  }
  // Updates without queries (a planner kept current while nothing plans) are told now and then.
  if (roadmap_changes.size() > kMaxNotedChanges) invalidate_roadmap();
}

void MlsPlanner::Impl::invalidate_roadmap() {
  Impl& m = *this;
  if (roadmap_changes.empty() || !m.lazy || !m.planner_ready) {
    roadmap_changes.clear();
    return;
  }
  const int reach =
      1 + static_cast<int>(std::ceil(turning_radius(m.params.footprint) / map.resolution()));
  const std::vector<mapping::CellIndex> changed = std::move(roadmap_changes);
  roadmap_changes.clear();
  const detail::DenseCellMask near(changed, reach), crossed(changed, 1);
  auto on_segment = [&](const detail::DenseCellMask& mask, const ob::State* a, const ob::State* b) {
    const SurfaceState u = read_state(a), v = read_state(b);
    const mapping::CellIndex cu = map.cell_at(u.x, u.y), cv = map.cell_at(v.x, v.y);
    if (mask.box_outside(cu, cv)) return false;
    const int n = std::max(1, std::max(std::abs(cv.x - cu.x), std::abs(cv.y - cu.y)));
    for (int k = 0; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      if (mask.contains(map.cell_at(u.x + f * (v.x - u.x), u.y + f * (v.y - u.y)))) return true;
    }
    return false;
  };
  m.lazy->invalidate(
      [&](const ob::State* st) {
        const SurfaceState v = read_state(st);
        return near.contains(map.cell_at(v.x, v.y));
      },
      [&](const ob::State* a, const ob::State* b) { return on_segment(near, a, b); },
      [&](const ob::State* a, const ob::State* b) { return on_segment(crossed, a, b); });
}

void MlsPlanner::update(const mapping::MlsMap& map, const mapping::MapDelta& delta) {
  Impl& m = *impl_;
  if (&map != &m.map)
    throw std::invalid_argument("MlsPlanner::update: the map is not the one the planner plans on");
  if (m.layer.revision != map.revision()) {
    throw std::logic_error("MlsPlanner::update: the traversability layer reflects map revision " +
                           std::to_string(m.layer.revision) + ", the map is at " +
                           std::to_string(map.revision()) + "; update it first");
  }
  if (!delta.follows(m.revision) || delta.revision != map.revision()) {
    m.recompute();
    return;
  }
  const GraphUpdate g = update_patch_graph(*m.graph, map, m.layer, delta, m.params.traversability);
  m.revision = map.revision();
  if (delta.cells.empty()) return;
  if (g.full ||
      m.outgrew_space()) {  // the space's bounds must hold the map: new space, new roadmap
    m.build_space();
    m.grow_to_density();
    return;
  }
  if (!m.lazy) {
    m.make_planner();  // PRM* checked its edges when it built them: start afresh (RRT*: no roadmap)
    m.grow_to_density();
    return;
  }
  if (m.planner_ready) m.note_roadmap_changes(g.changes);
  m.grow_to_density();
}

}  // namespace strata::planning
