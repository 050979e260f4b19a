// Preprocessing: the filters are plain loops; downsampling is PCL's (VoxelGrid or
// ApproximateVoxelGrid). One of the three files of the module that include PCL.

#include <pcl/filters/approximate_voxel_grid.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <strata/estimation/preprocess.hpp>

namespace strata::estimation {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points) {
    if (p.allFinite()) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = true;
  return cloud;
}

// VoxelGrid numbers voxels with one 32-bit integer over the bounding box; past that it prints
// a warning and returns the input unfiltered, which would silently skip the downsampling.
bool fits_voxel_grid(const pcl::PointCloud<pcl::PointXYZ>& cloud, double voxel_size) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const auto& p : cloud) {
    lo = lo.cwiseMin(p.getVector3fMap());
    hi = hi.cwiseMax(p.getVector3fMap());
  }
  double cells = 1.0;
  for (int i = 0; i < 3; ++i) cells *= std::floor((hi[i] - lo[i]) / voxel_size) + 1.0;
  return cells < static_cast<double>(std::numeric_limits<std::int32_t>::max());
}

}  // namespace

std::string validate(const PreprocessParams& p) {
  if (!(p.min_range >= 0.0) || !std::isfinite(p.min_range)) {
    return "min_range must be finite and >= 0, got " + std::to_string(p.min_range);
  }
  if (!(p.max_range > p.min_range)) {
    return "max_range must exceed min_range, got " + std::to_string(p.max_range);
  }
  if (!(p.voxel_size >= 0.0) || !std::isfinite(p.voxel_size)) {
    return "voxel_size must be finite and >= 0, got " + std::to_string(p.voxel_size);
  }
  return {};
}

std::vector<Eigen::Vector3f> remove_nonfinite(const std::vector<Eigen::Vector3f>& points) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    if (p.allFinite()) out.push_back(p);
  }
  return out;
}

std::vector<Eigen::Vector3f> range_filter(const std::vector<Eigen::Vector3f>& points,
                                          double min_range, double max_range) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(points.size());
  const double lo2 = min_range * min_range;
  const double hi2 = max_range * max_range;
  for (const auto& p : points) {
    const double r2 = p.cast<double>().squaredNorm();
    if (p.allFinite() && r2 >= lo2 && r2 < hi2) out.push_back(p);
  }
  return out;
}

std::vector<Eigen::Vector3f> voxel_downsample(const std::vector<Eigen::Vector3f>& points,
                                              double voxel_size, bool approximate) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size)) {
    throw std::invalid_argument("voxel_downsample: voxel_size must be positive, got " +
                                std::to_string(voxel_size));
  }
  const auto cloud = to_pcl(points);
  if (cloud->empty()) return {};
  pcl::PointCloud<pcl::PointXYZ> filtered;
  const auto leaf = static_cast<float>(voxel_size);
  if (approximate || !fits_voxel_grid(*cloud, voxel_size)) {
    pcl::ApproximateVoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(filtered);
  } else {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(filtered);
  }
  std::vector<Eigen::Vector3f> out;
  out.reserve(filtered.size());
  for (const auto& p : filtered) out.emplace_back(p.x, p.y, p.z);
  return out;
}

FilteredCloud preprocess(const std::vector<Eigen::Vector3f>& points,
                         const PreprocessParams& params) {
  const std::string problem = validate(params);
  if (!problem.empty()) throw std::invalid_argument("preprocess: " + problem);
  FilteredCloud out;
  std::vector<Eigen::Vector3f> finite = remove_nonfinite(points);
  out.dropped_nonfinite = points.size() - finite.size();
  std::vector<Eigen::Vector3f> in_range = range_filter(finite, params.min_range, params.max_range);
  out.dropped_range = finite.size() - in_range.size();
  out.points = params.voxel_size > 0.0
                   ? voxel_downsample(in_range, params.voxel_size, params.approximate)
                   : std::move(in_range);
  return out;
}

}  // namespace strata::estimation
