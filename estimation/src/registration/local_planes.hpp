#pragma once
// Internal: a local plane at every point of a target cloud, for point-to-plane residuals.

#include "point_index.hpp"

#include <Eigen/Core>
#include <vector>

namespace strata::estimation::detail {

/// normals[i] is the unit normal of the plane fitted to point i and its neighbours, or zero
/// where the neighbourhood is not planar (too few points, or surface variation
/// lambda_min / (lambda_0 + lambda_1 + lambda_2) above `max_variation`).
struct LocalPlanes {
  std::vector<Eigen::Vector3f> normals;
};

LocalPlanes fit_local_planes(const std::vector<Eigen::Vector3f>& points, const PointIndex& index,
                             int neighbours, double max_variation);

}  // namespace strata::estimation::detail
