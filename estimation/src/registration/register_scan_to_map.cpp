#include <cmath>
#include <stdexcept>
#include <strata/estimation/register_scan_to_map.hpp>
#include <strata/mapping/map_range.hpp>

#include "coarse_alignment.hpp"
#include "pose_refinement.hpp"

namespace strata::estimation {
namespace {

// A point may lie this far above or below a wall's span and still be measured against it [m]:
// the top and bottom of a vertical patch are known to the height noise only.
constexpr double kWallSpanMargin = 0.05;
// Points this close above a wall's bottom are not measured against the wall: they are mostly
// floor in front of it (in a cell the map has not seen yet), which would pull the scan towards
// the wall [m].
constexpr double kWallFootClearance = 0.1;

// The closest surface to p: the horizontal patch of its cell nearest in height (within
// max_height_distance of it), or a wall line around it whose span holds p's height, within
// max_wall_distance of it and facing the sensor at `origin` where its seen side is known. Sets
// c.n to zero when nothing is within max_distance.
detail::Correspondence closest_surface(const Eigen::Vector3d& p, const Eigen::Vector2d& origin,
                                       const mapping::MlsMap& map,
                                       const RegistrationMapLayer& surfaces, int radius,
                                       double max_distance, double max_wall_distance,
                                       double max_height_distance) {
  detail::Correspondence best;
  best.n.setZero();
  best.distance = max_distance;
  const mapping::CellIndex cell = map.cell_at(p.x(), p.y());
  const auto surface = [&](double top) {
    const double r = std::abs(p.z() - top);
    if (r < best.distance && r <= max_height_distance) {
      best.distance = r;
      best.q = Eigen::Vector3d(p.x(), p.y(), top);
      best.n = Eigen::Vector3d::UnitZ();
    }
  };
  for (const mapping::Patch& patch : map.patches(cell)) {
    if (!patch.is_vertical()) surface(patch.mean);
  }
  // A deck or a ramp's plank, seen from above and below, is one vertical patch per cell: with
  // only horizontal patches its points went unmatched or matched to the road 1 m below, and
  // the estimate slid along the bridge. A point at or above a slab top lies on it.
  if (const std::vector<float>* tops = surfaces.slab_tops(cell)) {
    for (const float top : *tops) {
      if (p.z() >= top - kWallSpanMargin) surface(top);
    }
  }
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const std::vector<WallLine>* walls = surfaces.walls({cell.x + dx, cell.y + dy});
      if (!walls) continue;
      for (const WallLine& w : *walls) {
        if (p.z() < w.bottom + kWallFootClearance || p.z() > w.top + kWallSpanMargin) continue;
        if (w.seen_side_known && w.n.dot(origin - p.head<2>()) <= 0.0) continue;  // its far face
        const double r = std::abs(w.n.dot(p.head<2>() - w.q));
        if (r > max_wall_distance) continue;
        if (r < best.distance) {
          best.distance = r;
          best.q = Eigen::Vector3d(w.q.x(), w.q.y(), p.z());
          best.n = Eigen::Vector3d(w.n.x(), w.n.y(), 0.0);
        }
      }
    }
  }
  return best;
}

}  // namespace

RegistrationResult register_scan_to_map(const std::vector<Eigen::Vector3f>& source,
                                        const mapping::MlsMap& map,
                                        const Eigen::Isometry3d& T_map_source_init,
                                        const RegistrationParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("register_scan_to_map: " + problem);
  return register_scan_to_map(source, map,
                              RegistrationMapLayer(map, params.refine.wall_search_cells),
                              T_map_source_init, params);
}

RegistrationResult register_scan_to_map(const std::vector<Eigen::Vector3f>& source,
                                        const mapping::MlsMap& map,
                                        const RegistrationMapLayer& surfaces,
                                        const Eigen::Isometry3d& T_map_source_init,
                                        const RegistrationParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("register_scan_to_map: " + problem);
  if (surfaces.wall_search_cells() != params.refine.wall_search_cells) {
    throw std::invalid_argument(
        "register_scan_to_map: the layer's wall_search_cells differs from the params'");
  }
  using detail::failed_result;
  if (!T_map_source_init.matrix().allFinite()) {
    return failed_result(T_map_source_init, RegistrationFailure::invalid_input,
                         "initial guess is not finite");
  }
  // Points moved that far lose all precision in float, or overflow it (PCL then aborts).
  if (!(T_map_source_init.translation().cwiseAbs().maxCoeff() <= mapping::kMaxAbsCoordinate)) {
    return failed_result(T_map_source_init, RegistrationFailure::invalid_input,
                         "initial guess is more than 1e6 m from the origin");
  }
  if (source.empty()) {
    return failed_result(T_map_source_init, RegistrationFailure::invalid_input,
                         "empty source cloud");
  }
  if (map.patch_count() == 0) {
    return failed_result(T_map_source_init, RegistrationFailure::invalid_input, "empty map");
  }

  const int radius = params.refine.wall_search_cells;
  const Eigen::Vector2d centre = T_map_source_init.translation().head<2>();
  const detail::CoarseAlignment coarse =
      detail::coarse_align(source, surface_samples(map, centre, params.coarse.map_radius),
                           T_map_source_init, params.coarse);

  const double max_distance = params.refine.max_correspondence_distance;
  // Which face of a wall the sensor sees is judged from its initial position.
  const Eigen::Vector2d origin = T_map_source_init.translation().head<2>();
  const auto associate_within = [&](double max_height_distance) -> detail::Associate {
    return [&, max_height_distance](const std::vector<Eigen::Vector3d>& points,
                                    std::vector<detail::Correspondence>& out) {
      out.reserve(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        detail::Correspondence c =
            closest_surface(points[i], origin, map, surfaces, radius, max_distance,
                            params.refine.max_wall_distance, max_height_distance);
        if (c.n.isZero()) continue;
        c.source = static_cast<int>(i);
        out.push_back(c);
      }
    };
  };
  const detail::Associate associate = associate_within(max_distance);
  // Near the optimum a point far above or below its cell's horizontal surface is on something
  // else (a wall beside the floor, pieces of a far wall seen at a grazing angle) and would pull
  // the height and tilt with the robust loss's constant force; the last rounds leave such
  // points out. (Where the rounds before stopped well off the truth they keep it there: on
  // 3DTK's rough guesses scan-to-map lands 9.7 instead of 7.1 cm off; see the README.)
  const double finish_height = params.refine.max_height_distance;
  const detail::Associate finish = associate_within(finish_height);
  RegistrationResult result = detail::refine_pose(
      source, coarse.T_target_source, associate, params.refine,
      finish_height > 0.0 && finish_height < max_distance ? &finish : nullptr, &T_map_source_init);
  result.coarse_iterations = coarse.iterations;
  return result;
}

}  // namespace strata::estimation
