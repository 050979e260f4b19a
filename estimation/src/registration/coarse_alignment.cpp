// Internal: PCL ICP / GICP as the coarse stage. One of the three files of the module that include
// PCL (the registration headers are the slowest of them to compile).

#include "coarse_alignment.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>

#include <cstdint>
#include <strata/estimation/preprocess.hpp>

namespace strata::estimation::detail {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  return cloud;
}

template <typename Registration>
CoarseAlignment run(Registration& reg, const Cloud::Ptr& source, const Cloud::Ptr& target,
                    const Eigen::Isometry3d& T_init, const CoarseParams& params) {
  reg.setInputSource(source);
  reg.setInputTarget(target);
  reg.setMaxCorrespondenceDistance(params.max_correspondence_distance);
  reg.setMaximumIterations(params.max_iterations);
  reg.setTransformationEpsilon(params.transformation_epsilon);
  Cloud aligned;
  reg.align(aligned, T_init.matrix().cast<float>());
  CoarseAlignment out;
  out.T_target_source = T_init;
  out.pcl_converged = reg.hasConverged();
  out.iterations = static_cast<int>(reg.nr_iterations_);
  const Eigen::Matrix4d T = reg.getFinalTransformation().template cast<double>();
  if (T.allFinite()) {
    // Re-orthonormalize: PCL accumulates the transform in float.
    out.T_target_source.linear() =
        Eigen::Quaterniond(T.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
    out.T_target_source.translation() = T.topRightCorner<3, 1>();
  }
  return out;
}

// Exposes the protected iteration counter of PCL's registration classes.
template <typename Base>
struct Counted : Base {
  using Base::nr_iterations_;
};

}  // namespace

CoarseAlignment coarse_align(const std::vector<Eigen::Vector3f>& source,
                             const std::vector<Eigen::Vector3f>& target,
                             const Eigen::Isometry3d& T_target_source_init,
                             const CoarseParams& params) {
  CoarseAlignment keep;
  keep.T_target_source = T_target_source_init;
  if (params.method == CoarseMethod::none) return keep;
  const auto src = to_pcl(voxel_downsample(source, params.voxel_size));
  const auto tgt = to_pcl(voxel_downsample(target, params.voxel_size));
  if (src->size() < 10 || tgt->size() < 10) return keep;
  if (params.method == CoarseMethod::gicp) {
    Counted<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> gicp;
    return run(gicp, src, tgt, T_target_source_init, params);
  }
  Counted<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> icp;
  return run(icp, src, tgt, T_target_source_init, params);
}

}  // namespace strata::estimation::detail
