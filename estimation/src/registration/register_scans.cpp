#include <stdexcept>
#include <strata/estimation/register_scans.hpp>
#include <strata/mapping/map_range.hpp>

#include "coarse_alignment.hpp"
#include "local_planes.hpp"
#include "point_index.hpp"
#include "pose_refinement.hpp"

namespace strata::estimation {

RegistrationResult register_scans(const std::vector<Eigen::Vector3f>& source,
                                  const std::vector<Eigen::Vector3f>& target,
                                  const Eigen::Isometry3d& T_target_source_init,
                                  const RegistrationParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("register_scans: " + problem);
  using detail::failed_result;
  if (!T_target_source_init.matrix().allFinite()) {
    return failed_result(T_target_source_init, RegistrationFailure::invalid_input,
                         "initial guess is not finite");
  }
  // Points moved that far lose all precision in float, or overflow it (PCL then aborts).
  if (!(T_target_source_init.translation().cwiseAbs().maxCoeff() <= mapping::kMaxAbsCoordinate)) {
    return failed_result(T_target_source_init, RegistrationFailure::invalid_input,
                         "initial guess is more than 1e6 m from the origin");
  }
  if (source.empty() || target.empty()) {
    return failed_result(T_target_source_init, RegistrationFailure::invalid_input,
                         source.empty() ? "empty source cloud" : "empty target cloud");
  }

  const detail::CoarseAlignment coarse =
      detail::coarse_align(source, target, T_target_source_init, params.coarse);

  const detail::PointIndex index(target);
  detail::LocalPlanes planes(target, index, params.refine.plane_neighbours,
                             params.refine.max_plane_variation);
  const auto max_distance = static_cast<float>(params.refine.max_correspondence_distance);
  const bool point_to_point = params.refine.metric == ScanMetric::point_to_point;

  // Each source point against the local plane at its nearest target point. A nearest point
  // without a plane (an edge, foliage) still counts for fitness and inliers.
  const detail::Associate associate = [&](const std::vector<Eigen::Vector3d>& points,
                                          std::vector<detail::Correspondence>& out) {
    out.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto nn = index.nearest(points[i].cast<float>(), max_distance);
      if (nn.index < 0) continue;
      const auto j = static_cast<std::size_t>(nn.index);
      detail::Correspondence c;
      c.source = static_cast<int>(i);
      c.q = target[j].cast<double>();
      c.n = planes.normal(j).cast<double>();
      c.distance = std::sqrt(static_cast<double>(nn.squared_distance));
      if (!point_to_point) {
        out.push_back(c);
        continue;
      }
      // Point to point as three planes through q, one per axis: the same squared distance.
      for (int axis = 0; axis < 3; ++axis) {
        c.n = Eigen::Vector3d::Unit(axis);
        out.push_back(c);
        c.counted = false;  // the point counts once in fitness and inliers
      }
    }
  };

  RegistrationResult result = detail::refine_pose(source, coarse.T_target_source, associate,
                                                  params.refine, nullptr, &T_target_source_init);
  result.coarse_iterations = coarse.iterations;
  return result;
}

}  // namespace strata::estimation
