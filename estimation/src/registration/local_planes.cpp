#include "local_planes.hpp"

#include <Eigen/Eigenvalues>

namespace strata::estimation::detail {

LocalPlanes::LocalPlanes(const std::vector<Eigen::Vector3f>& points, const PointIndex& index,
                         int neighbours, double max_variation)
    : points_(points),
      index_(index),
      neighbours_(neighbours),
      max_variation_(max_variation),
      normals_(points.size(), Eigen::Vector3f::Zero()),
      fitted_(points.size(), 0) {}

const Eigen::Vector3f& LocalPlanes::normal(std::size_t i) {
  if (!fitted_[i]) {
    normals_[i] = fit(i);
    fitted_[i] = 1;
  }
  return normals_[i];
}

Eigen::Vector3f LocalPlanes::fit(std::size_t i) {
  index_.knn(points_[i], neighbours_, idx_, d2_);
  if (idx_.size() < 5) return Eigen::Vector3f::Zero();  // a plane through fewer says little
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int j : idx_) mean += points_[static_cast<std::size_t>(j)].cast<double>();
  mean /= static_cast<double>(idx_.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int j : idx_) {
    const Eigen::Vector3d d = points_[static_cast<std::size_t>(j)].cast<double>() - mean;
    cov += d * d.transpose();
  }
  // The normal is the direction of least spread; the surface variation (Pauly et al. 2002)
  // tells a plane from a corner, an edge or foliage.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov);
  const double total = eig.eigenvalues().sum();
  if (!(total > 0.0) || eig.eigenvalues()[0] / total > max_variation_) {
    return Eigen::Vector3f::Zero();
  }
  return eig.eigenvectors().col(0).normalized().cast<float>();
}

}  // namespace strata::estimation::detail
