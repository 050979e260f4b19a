#include "local_planes.hpp"

#include <Eigen/Eigenvalues>

namespace strata::estimation::detail {

LocalPlanes fit_local_planes(const std::vector<Eigen::Vector3f>& points, const PointIndex& index,
                             int neighbours, double max_variation) {
  LocalPlanes planes;
  planes.normals.assign(points.size(), Eigen::Vector3f::Zero());
  std::vector<int> idx;
  std::vector<float> d2;
  for (std::size_t i = 0; i < points.size(); ++i) {
    index.knn(points[i], neighbours, idx, d2);
    if (idx.size() < 5) continue;  // a plane through fewer points says little
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j : idx) mean += points[static_cast<std::size_t>(j)].cast<double>();
    mean /= static_cast<double>(idx.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int j : idx) {
      const Eigen::Vector3d d = points[static_cast<std::size_t>(j)].cast<double>() - mean;
      cov += d * d.transpose();
    }
    // The normal is the direction of least spread; the surface variation (Pauly et al. 2002)
    // tells a plane from a corner, an edge or vegetation.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    const double total = eig.eigenvalues().sum();
    if (!(total > 0.0) || eig.eigenvalues()[0] / total > max_variation) continue;
    planes.normals[i] = eig.eigenvectors().col(0).normalized().cast<float>();
  }
  return planes;
}

}  // namespace strata::estimation::detail
