#include <cmath>
#include <stdexcept>
#include <strata/exploration/coverage.hpp>
#include <strata/mapping/map_range.hpp>
#include <strata/mapping/neighbours.hpp>
#include <strata/planning/patch_graph.hpp>
#include <strata/planning/travel_costs.hpp>
#include <string>

namespace strata::exploration {

CoverageReference::CoverageReference(mapping::MlsMap truth, const Eigen::Vector3d& start_world,
                                     const CoverageParams& params)
    : truth_(std::move(truth)), params_(params) {
  const mapping::TraversabilityMap t =
      mapping::compute_traversability(truth_, params.traversability);
  const planning::PatchGraph graph = planning::build_patch_graph(truth_, t, params.cost);
  const mapping::CellIndex c = truth_.cell_at(start_world.x(), start_world.y());
  const std::optional<int> level = mapping::closest_level(
      truth_.patches(c), static_cast<float>(start_world.z()),
      static_cast<float>(params.traversability.max_step + params.height_tolerance));
  if (!level) {
    throw std::invalid_argument("coverage: the start (" + std::to_string(start_world.x()) + ", " +
                                std::to_string(start_world.y()) +
                                ") stands on no ground-truth patch");
  }
  // From a start the robot cannot drive on, nothing but the start would count as reachable.
  const std::optional<std::uint32_t> node = graph.node({c, *level});
  if (!node || !graph.traversable(*node)) {
    throw std::invalid_argument("coverage: the start " + mapping::position_text(start_world) +
                                " is not on traversable ground (too steep, rough, or too close to "
                                "an obstacle for the robot)");
  }
  const planning::TravelCosts costs = planning::travel_costs(graph, {c, *level});
  truth_.for_each_cell([&](mapping::CellIndex cell, mapping::PatchRange patches) {
    for (int i = 0; i < static_cast<int>(patches.size()); ++i) {
      if (patches[i].is_vertical() || !costs.reachable({cell, i})) continue;
      const Eigen::Vector2d xy = truth_.cell_center(cell);
      points_.emplace_back(xy.x(), xy.y(), patches[i].mean);
    }
  });
}

double CoverageReference::coverage(const mapping::MlsMap& built, const ExplorationLayer& layer,
                                   const Eigen::Isometry3d& T_map_world) const {
  return coverage(
      [&](const Eigen::Vector3d& p, double tolerance) {
        const mapping::CellIndex c = built.cell_at(p.x(), p.y());
        const mapping::PatchRange patches = built.patches(c);
        for (int i = 0; i < static_cast<int>(patches.size()); ++i) {
          if (std::abs(patches[i].mean - p.z()) > tolerance) continue;
          const std::optional<PatchState> s = layer.state({c, i});
          if (s && *s == PatchState::explored) return true;
        }
        return false;
      },
      T_map_world);
}

double CoverageReference::coverage(
    const std::function<bool(const Eigen::Vector3d&, double)>& explored,
    const Eigen::Isometry3d& T_map_world) const {
  if (points_.empty()) return 0.0;
  std::size_t covered = 0;
  for (const Eigen::Vector3d& p_world : points_) {
    if (explored(T_map_world * p_world, params_.height_tolerance)) ++covered;
  }
  return static_cast<double>(covered) / static_cast<double>(points_.size());
}

MapError CoverageReference::map_error(const mapping::MlsMap& built,
                                      const Eigen::Isometry3d& T_map_world) const {
  MapError e;
  const Eigen::Isometry3d T_world_map = T_map_world.inverse();
  double sum = 0.0;
  built.for_each_cell([&](mapping::CellIndex cell, mapping::PatchRange patches) {
    const Eigen::Vector2d xy = built.cell_center(cell);
    for (const mapping::Patch& patch : patches) {
      if (patch.is_vertical()) continue;
      const Eigen::Vector3d p = T_world_map * Eigen::Vector3d(xy.x(), xy.y(), patch.mean);
      double best = params_.error_gate;
      bool found = false;
      for (const mapping::Patch& t : truth_.patches(truth_.cell_at(p.x(), p.y()))) {
        if (t.is_vertical()) continue;
        const double d = std::abs(t.mean - p.z());
        if (d <= best) {
          best = d;
          found = true;
        }
      }
      if (found) {
        sum += best * best;
        ++e.matched;
      } else {
        ++e.unmatched;
      }
    }
  });
  e.rmse = e.matched ? std::sqrt(sum / static_cast<double>(e.matched)) : 0.0;
  return e;
}

}  // namespace strata::exploration
