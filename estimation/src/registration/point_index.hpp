#pragma once
// Internal: nearest-neighbour queries on a fixed cloud (PCL's kd-tree behind a pimpl, so that
// only point_index.cpp compiles PCL's search headers).

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace strata::estimation::detail {

/// A kd-tree over a copy of `points`. Queries are const and may run concurrently.
class PointIndex {
 public:
  explicit PointIndex(const std::vector<Eigen::Vector3f>& points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  struct Neighbour {
    int index = -1;          ///< -1: none within the distance.
    float squared_distance = 0.0f;  ///< [m^2]
  };
  /// The nearest point within `max_distance` [m] of `p`.
  Neighbour nearest(const Eigen::Vector3f& p, float max_distance) const;

  /// The `k` nearest points of `p` (fewer when the cloud is smaller), closest first.
  void knn(const Eigen::Vector3f& p, int k, std::vector<int>& indices,
           std::vector<float>& squared_distances) const;

  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata::estimation::detail
