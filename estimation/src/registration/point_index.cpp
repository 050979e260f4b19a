// Internal: the kd-tree behind PointIndex. One of the three files of the module that include PCL.

#include "point_index.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>

namespace strata::estimation::detail {

struct PointIndex::Impl {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  std::size_t size = 0;
};

PointIndex::PointIndex(const std::vector<Eigen::Vector3f>& points) : impl_(new Impl) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  impl_->size = cloud->size();
  // A kd-tree over no points is invalid in FLANN; queries on an empty index find nothing.
  if (!cloud->empty()) impl_->tree.setInputCloud(cloud);
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

std::size_t PointIndex::size() const { return impl_->size; }

PointIndex::Neighbour PointIndex::nearest(const Eigen::Vector3f& p, float max_distance) const {
  if (impl_->size == 0) return {};
  pcl::Indices idx(1);
  std::vector<float> d2(1);
  if (impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, idx, d2) < 1) return {};
  if (d2[0] > max_distance * max_distance) return {};
  return {static_cast<int>(idx[0]), d2[0]};
}

void PointIndex::knn(const Eigen::Vector3f& p, int k, std::vector<int>& indices,
                     std::vector<float>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (impl_->size == 0 || k <= 0) return;
  pcl::Indices idx;
  impl_->tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), k, idx, squared_distances);
  indices.assign(idx.begin(), idx.end());
}

}  // namespace strata::estimation::detail
