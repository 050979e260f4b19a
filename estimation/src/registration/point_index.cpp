// Internal: the kd-tree behind PointIndex.

#include "point_index.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace strata::estimation::detail {

// Up to `capacity` (index, squared distance) pairs, closest first; `bound` is the distance a
// new candidate must beat, which prunes the search.
struct PointIndex::Candidates {
  int capacity = 1;
  float bound = 0.0f;
  std::vector<std::pair<float, std::int32_t>> items;

  void offer(float d2, std::int32_t i) {
    if (d2 >= bound) return;
    auto it = std::upper_bound(items.begin(), items.end(), std::make_pair(d2, i));
    items.insert(it, {d2, i});
    if (static_cast<int>(items.size()) > capacity) items.pop_back();
    if (static_cast<int>(items.size()) == capacity) bound = items.back().first;
  }
};

PointIndex::PointIndex(const std::vector<Eigen::Vector3f>& points) : points_(points) {
  original_.resize(points_.size());
  std::iota(original_.begin(), original_.end(), 0);
  if (!points_.empty()) {
    nodes_.reserve(2 * points_.size() / kLeafSize + 2);
    build(0, static_cast<std::int32_t>(points_.size()));
  }
}

std::int32_t PointIndex::build(std::int32_t begin, std::int32_t end) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  if (end - begin <= kLeafSize) {
    nodes_[static_cast<std::size_t>(id)].begin = begin;
    nodes_[static_cast<std::size_t>(id)].end = end;
    return id;
  }
  Eigen::Vector3f lo = points_[static_cast<std::size_t>(begin)], hi = lo;
  for (std::int32_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(points_[static_cast<std::size_t>(i)]);
    hi = hi.cwiseMax(points_[static_cast<std::size_t>(i)]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  // Median split on the widest axis; points and their original indices move together.
  std::vector<std::int32_t> order(static_cast<std::size_t>(end - begin));
  std::iota(order.begin(), order.end(), begin);
  const std::int32_t mid = (end - begin) / 2;
  std::nth_element(order.begin(), order.begin() + mid, order.end(),
                   [&](std::int32_t a, std::int32_t b) {
                     return points_[static_cast<std::size_t>(a)][axis] <
                            points_[static_cast<std::size_t>(b)][axis];
                   });
  std::vector<Eigen::Vector3f> p(order.size());
  std::vector<std::int32_t> o(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    p[k] = points_[static_cast<std::size_t>(order[k])];
    o[k] = original_[static_cast<std::size_t>(order[k])];
  }
  std::copy(p.begin(), p.end(), points_.begin() + begin);
  std::copy(o.begin(), o.end(), original_.begin() + begin);
  const float split = points_[static_cast<std::size_t>(begin + mid)][axis];
  const std::int32_t left = build(begin, begin + mid);
  const std::int32_t right = build(begin + mid, end);
  Node& n = nodes_[static_cast<std::size_t>(id)];
  n.axis = axis;
  n.split = split;
  n.left = left;
  n.right = right;
  return id;
}

void PointIndex::search(std::int32_t node, const Eigen::Vector3f& p, Candidates& best) const {
  const Node& n = nodes_[static_cast<std::size_t>(node)];
  if (n.axis < 0) {
    for (std::int32_t i = n.begin; i < n.end; ++i) {
      best.offer((points_[static_cast<std::size_t>(i)] - p).squaredNorm(), i);
    }
    return;
  }
  const float d = p[n.axis] - n.split;
  const std::int32_t near = d < 0.0f ? n.left : n.right;
  const std::int32_t far = d < 0.0f ? n.right : n.left;
  search(near, p, best);
  if (d * d < best.bound) search(far, p, best);  // the other side may still hold a closer point
}

void PointIndex::search_nearest(std::int32_t node, const Eigen::Vector3f& p, std::int32_t& best,
                                float& best_d2) const {
  const Node& n = nodes_[static_cast<std::size_t>(node)];
  if (n.axis < 0) {
    for (std::int32_t i = n.begin; i < n.end; ++i) {
      const float d2 = (points_[static_cast<std::size_t>(i)] - p).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    return;
  }
  const float d = p[n.axis] - n.split;
  search_nearest(d < 0.0f ? n.left : n.right, p, best, best_d2);
  if (d * d < best_d2) search_nearest(d < 0.0f ? n.right : n.left, p, best, best_d2);
}

PointIndex::Neighbour PointIndex::nearest(const Eigen::Vector3f& p, float max_distance) const {
  if (points_.empty()) return {};
  std::int32_t best = -1;
  float best_d2 = max_distance * max_distance;
  search_nearest(0, p, best, best_d2);
  if (best < 0) return {};
  return {original_[static_cast<std::size_t>(best)], best_d2};
}

void PointIndex::knn(const Eigen::Vector3f& p, int k, std::vector<int>& indices,
                     std::vector<float>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (points_.empty() || k <= 0) return;
  Candidates best;
  best.capacity = k;
  best.bound = std::numeric_limits<float>::infinity();
  best.items.reserve(static_cast<std::size_t>(k) + 1);
  search(0, p, best);
  for (const auto& [d2, i] : best.items) {
    indices.push_back(original_[static_cast<std::size_t>(i)]);
    squared_distances.push_back(d2);
  }
}

}  // namespace strata::estimation::detail
