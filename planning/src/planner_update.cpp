// MlsPlanner::update: the patch graph and the roadmap follow map deltas (DESIGN.md 2).

#include <strata/planning/mls_planner.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cell_mask.hpp"
#include "planner_impl.hpp"

namespace strata::planning {

using detail::read_state;
using detail::SurfaceState;

void MlsPlanner::update(const mapping::MlsMap& map, const mapping::MapDelta& delta) {
  Impl& m = *impl_;
  if (&map != &m.map) throw std::invalid_argument("MlsPlanner::update: the map is not the one the planner plans on");
  if (m.layer.revision != map.revision()) {
    throw std::logic_error("MlsPlanner::update: the traversability layer reflects map revision " +
                           std::to_string(m.layer.revision) + ", the map is at " + std::to_string(map.revision()) +
                           "; update it first");
  }
  if (!delta.follows(m.revision) || delta.revision != map.revision()) {
    m.recompute();
    return;
  }
  update_patch_graph(*m.graph, map, m.layer, delta, m.params.traversability);
  m.revision = map.revision();
  if (delta.cells.empty()) return;
  if (m.outgrew_space()) {  // the space's bounds must hold the map: new space, new roadmap
    m.build_space();
    m.grow_to_density();
    return;
  }
  if (!m.lazy) {
    m.make_planner();  // PRM* checked its edges when it built them: start afresh (RRT*: no roadmap)
    m.grow_to_density();
    return;
  }
  if (m.planner_ready) {
    // Cells whose change can reach a vertex or an edge: traversability moves K + 1 cells from a
    // touched one, an edge's walk reads the next cell, and the footprint reaches half its diagonal.
    const int margin = mapping::propagation_iterations(m.params.traversability, map.resolution()) + 2 +
                       static_cast<int>(std::ceil(0.5 * std::hypot(m.params.footprint.length, m.params.footprint.width) /
                                                  map.resolution()));
    detail::CellMask near(map.tile_log2());
    for (const mapping::CellIndex c : delta.cells) near.mark_square(c, margin);
    auto affected_at = [&](double x, double y) { return near.contains(map.cell_at(x, y)); };
    m.lazy->invalidate(
        [&](const ob::State* st) {
          const SurfaceState v = read_state(st);
          return affected_at(v.x, v.y);
        },
        [&](const ob::State* a, const ob::State* b) {
          const SurfaceState u = read_state(a), v = read_state(b);
          const mapping::CellIndex cu = map.cell_at(u.x, u.y), cv = map.cell_at(v.x, v.y);
          // Most edges lie in tiles the change did not reach.
          const mapping::TileIndex tu = map.tile_of(cu), tv = map.tile_of(cv);
          if (std::abs(tu.x - tv.x) <= 1 && std::abs(tu.y - tv.y) <= 1 && !near.touches_tile(tu) &&
              !near.touches_tile(tv) && !near.touches_tile({tu.x, tv.y}) && !near.touches_tile({tv.x, tu.y})) {
            return false;
          }
          const int n = std::max(1, std::max(std::abs(cv.x - cu.x), std::abs(cv.y - cu.y)));
          for (int k = 0; k <= n; ++k) {
            const double f = static_cast<double>(k) / n;
            if (affected_at(u.x + f * (v.x - u.x), u.y + f * (v.y - u.y))) return true;
          }
          return false;
        });
  }
  m.grow_to_density();
}

}  // namespace strata::planning
