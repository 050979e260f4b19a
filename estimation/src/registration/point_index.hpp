#pragma once
// Internal: nearest-neighbour queries on a fixed cloud, a kd-tree of our own. PCL's KdTreeFLANN
// was the first choice, but FLANN wraps every single query in an OpenMP parallel region, which
// cost more than the search itself (the refinement queries every source point each round).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace strata::estimation::detail {

/// A kd-tree over a copy of `points` (leaves of up to kLeafSize points, split at the median of
/// the widest axis). Queries are const and may run concurrently.
class PointIndex {
 public:
  explicit PointIndex(const std::vector<Eigen::Vector3f>& points);

  struct Neighbour {
    int index = -1;                 ///< Into the input cloud; -1: none within the distance.
    float squared_distance = 0.0f;  ///< [m^2]
  };
  /// The nearest point within `max_distance` [m] of `p`.
  Neighbour nearest(const Eigen::Vector3f& p, float max_distance) const;

  /// The `k` nearest points of `p` (fewer when the cloud is smaller), closest first.
  void knn(const Eigen::Vector3f& p, int k, std::vector<int>& indices,
           std::vector<float>& squared_distances) const;

  std::size_t size() const { return points_.size(); }

 private:
  static constexpr int kLeafSize = 12;
  struct Node {
    float split = 0.0f;
    std::int32_t axis = -1;              ///< -1: leaf over [begin, end) of points_.
    std::int32_t begin = 0, end = 0;     ///< Leaf range.
    std::int32_t left = -1, right = -1;  ///< Children (inner nodes).
  };
  /// The best candidates so far, sorted by distance, at most `capacity`.
  struct Candidates;

  std::int32_t build(std::int32_t begin, std::int32_t end);
  void search(std::int32_t node, const Eigen::Vector3f& p, Candidates& best) const;
  /// The 1-NN special case: no candidate list, best point and distance in two scalars.
  void search_nearest(std::int32_t node, const Eigen::Vector3f& p, std::int32_t& best,
                      float& best_d2) const;

  std::vector<Eigen::Vector3f> points_;  ///< Permuted so that every leaf is contiguous.
  std::vector<std::int32_t> original_;   ///< Index in the input of points_[i].
  std::vector<Node> nodes_;
};

}  // namespace strata::estimation::detail
