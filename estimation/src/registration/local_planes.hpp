#pragma once
// Internal: the local plane at a point of a target cloud, for point-to-plane residuals. Fitted
// on first use and cached: a registration only ever asks for the target points it matched.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "point_index.hpp"

namespace strata::estimation::detail {

class LocalPlanes {
 public:
  /// `points` and `index` (built over the same points) must outlive this object.
  LocalPlanes(const std::vector<Eigen::Vector3f>& points, const PointIndex& index, int neighbours,
              double max_variation);

  /// The unit normal of the plane fitted to point i and its neighbours, or zero where the
  /// neighbourhood is not planar (fewer than 5 points, or surface variation
  /// lambda_min / (lambda_0 + lambda_1 + lambda_2) above max_variation). Not thread-safe.
  const Eigen::Vector3f& normal(std::size_t i);

 private:
  Eigen::Vector3f fit(std::size_t i);

  const std::vector<Eigen::Vector3f>& points_;
  const PointIndex& index_;
  int neighbours_;
  double max_variation_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<std::uint8_t> fitted_;
  std::vector<int> idx_;  // scratch of fit()
  std::vector<float> d2_;
};

}  // namespace strata::estimation::detail
