#include "metascan.hpp"

#include <algorithm>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/register_scans.hpp>

namespace strata::estimation::detail {

std::vector<Eigen::Vector3f> metascan_cloud(const std::vector<Eigen::Vector3f>& raw,
                                            const PreprocessParams& pre, double voxel_size) {
  PreprocessParams p = pre;
  p.voxel_size = voxel_size;
  return preprocess(raw, p).points;
}

void Metascan::add(std::size_t index, std::vector<Eigen::Vector3f> points) {
  scans_.emplace_back(index, std::move(points));
  while (scans_.size() > keep_) scans_.pop_front();
}

std::vector<Eigen::Vector3f> Metascan::target(const PoseOf& T_map_sensor) const {
  std::vector<Eigen::Vector3f> out;
  std::size_t n = 0;
  for (const auto& s : scans_) n += s.second.size();
  out.reserve(n);
  for (const auto& [k, points] : scans_) {
    const Eigen::Isometry3f T = T_map_sensor(k).cast<float>();
    for (const Eigen::Vector3f& p : points) out.push_back(T * p);
  }
  return out;
}

RefinementStats refine_jointly(const ScanStore& store, std::vector<Eigen::Isometry3d>& T_map_base,
                               const PoseOf& T_base_sensor, const PreprocessParams& pre,
                               const MetascanParams& params, const RegistrationParams& registration,
                               const AcceptanceParams& acceptance) {
  RefinementStats stats;
  const std::size_t n = T_map_base.size();
  if (n < 2) return stats;
  std::vector<std::vector<Eigen::Vector3f>> clouds(n);
  for (std::size_t k = 0; k < n; ++k)
    clouds[k] = metascan_cloud(store.get(k), pre, params.voxel_size);
  const double r2 = params.refinement_radius * params.refinement_radius;
  for (int round = 0; round < params.refinement_rounds; ++round) {
    ++stats.rounds;
    stats.last_move = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
      std::vector<Eigen::Vector3f> target;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i ||
            (T_map_base[j].translation() - T_map_base[i].translation()).squaredNorm() > r2)
          continue;
        const Eigen::Isometry3f T = (T_map_base[j] * T_base_sensor(j)).cast<float>();
        for (const Eigen::Vector3f& p : clouds[j]) target.push_back(T * p);
      }
      if (target.empty()) continue;
      const Eigen::Isometry3d T_bs = T_base_sensor(i);
      ++stats.registrations;
      const RegistrationResult reg =
          register_scans(clouds[i], target, T_map_base[i] * T_bs, registration);
      const Eigen::Isometry3d T_new = reg.T_target_source * T_bs.inverse();
      const Eigen::Isometry3d d = T_map_base[i].inverse() * T_new;
      const double moved = d.translation().norm();
      if (!reg.ok() || reg.inlier_ratio < acceptance.min_inlier_ratio ||
          reg.fitness > acceptance.max_fitness || moved > acceptance.max_translation ||
          Eigen::AngleAxisd(d.linear()).angle() > acceptance.max_rotation) {
        ++stats.rejected;
        continue;
      }
      T_map_base[i] = T_new;
      stats.last_move = std::max(stats.last_move, moved);
    }
    if (stats.last_move < 1e-3) break;
  }
  return stats;
}

}  // namespace strata::estimation::detail
