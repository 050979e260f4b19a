#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <strata/estimation/trajectory_error.hpp>
#include <string>

namespace strata::estimation {

ErrorStats error_stats(std::vector<double> values) {
  ErrorStats s;
  s.count = values.size();
  if (values.empty()) return s;
  double sum = 0.0, sq = 0.0;
  for (double v : values) {
    sum += v;
    sq += v * v;
    s.max = std::max(s.max, v);
  }
  const double n = static_cast<double>(values.size());
  s.mean = sum / n;
  s.rmse = std::sqrt(sq / n);
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
  s.median = values[mid];
  if (values.size() % 2 == 0) {
    s.median = 0.5 * (s.median +
                      *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
  }
  return s;
}

Eigen::Isometry3d umeyama_alignment(const std::vector<Eigen::Vector3d>& source,
                                    const std::vector<Eigen::Vector3d>& target) {
  if (source.size() != target.size() || source.size() < 3) {
    throw std::invalid_argument(
        "umeyama_alignment: need two equally long sets of >= 3 points, got " +
        std::to_string(source.size()) + " and " + std::to_string(target.size()));
  }
  const double n = static_cast<double>(source.size());
  const Eigen::Vector3d mu_s =
      std::accumulate(source.begin(), source.end(), Eigen::Vector3d::Zero().eval()) / n;
  const Eigen::Vector3d mu_t =
      std::accumulate(target.begin(), target.end(), Eigen::Vector3d::Zero().eval()) / n;
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  // eq. 38: cross-covariance of target and source
  for (std::size_t i = 0; i < source.size(); ++i) {
    sigma += (target[i] - mu_t) * (source[i] - mu_s).transpose();
  }
  sigma /= n;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();  // eq. 39: fix a reflection
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixU() * S * svd.matrixV().transpose();  // eq. 40
  T.translation() = mu_t - T.linear() * mu_s;                  // eq. 42 with c = 1
  return T;
}

TrajectoryError trajectory_error(const std::vector<Eigen::Isometry3d>& estimate,
                                 const std::vector<Eigen::Isometry3d>& reference,
                                 const TrajectoryErrorParams& params) {
  if (estimate.size() != reference.size() || estimate.empty()) {
    throw std::invalid_argument("trajectory_error: the estimate has " +
                                std::to_string(estimate.size()) + " poses and the reference " +
                                std::to_string(reference.size()) +
                                "; they must be equal and non-zero");
  }
  TrajectoryError out;
  if (params.align_se3) {
    std::vector<Eigen::Vector3d> s, t;
    for (std::size_t i = 0; i < estimate.size(); ++i) {
      s.push_back(estimate[i].translation());
      t.push_back(reference[i].translation());
    }
    out.T_reference_estimate = umeyama_alignment(s, t);
  }
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Eigen::Isometry3d E = reference[i].inverse() * (out.T_reference_estimate * estimate[i]);
    out.ape_per_pose.push_back(E.translation().norm());
  }
  std::vector<double> rpe;
  for (std::size_t i = 0; i + 1 < estimate.size(); ++i) {
    const Eigen::Isometry3d dQ = reference[i].inverse() * reference[i + 1];
    const Eigen::Isometry3d dP = estimate[i].inverse() * estimate[i + 1];
    rpe.push_back((dQ.inverse() * dP).translation().norm());
  }
  out.ape = error_stats(out.ape_per_pose);
  out.rpe = error_stats(rpe);
  return out;
}

}  // namespace strata::estimation
