#include "loop_closure.hpp"

#include <algorithm>
#include <cstdint>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/register_scans.hpp>

#include "graph_edges.hpp"

namespace strata::estimation::detail {
namespace {

constexpr std::size_t kNever = SIZE_MAX;

std::vector<Eigen::Vector3f> loop_cloud(const ScanStore& store, std::size_t k,
                                        const PreprocessParams& pre, double voxel) {
  PreprocessParams p = pre;
  p.voxel_size = voxel;
  return preprocess(store.get(k), p).points;
}

}  // namespace

std::vector<PoseGraphEdge> close_loops(const LoopContext& ctx, std::size_t i,
                                       const LoopClosureParams& loops,
                                       const RegistrationParams& registration,
                                       const PreprocessParams& pre, double sigma_translation,
                                       double sigma_rotation, LoopTries& tries,
                                       std::size_t& candidates) {
  std::vector<PoseGraphEdge> out;
  tries.last_tried.resize(ctx.graph.nodes.size(), kNever);
  if (i < static_cast<std::size_t>(loops.min_separation) || loops.max_candidates == 0) return out;
  const Eigen::Isometry3d& T_i = ctx.graph.nodes[i].T_world_node;
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t j = 0; j + static_cast<std::size_t>(loops.min_separation) <= i; ++j) {
    const double d = (ctx.graph.nodes[j].T_world_node.translation() - T_i.translation()).norm();
    if (d > loops.search_radius) continue;
    if (tries.last_tried[j] != kNever &&
        i - tries.last_tried[j] < static_cast<std::size_t>(loops.retry_after))
      continue;
    near.emplace_back(d, j);
  }
  std::sort(near.begin(), near.end());
  if (near.empty()) return out;
  const std::vector<Eigen::Vector3f> source = loop_cloud(ctx.store, i, pre, loops.voxel_size);
  const Eigen::Isometry3d T_bs_i = ctx.T_base_sensor(i);
  for (std::size_t c = 0; c < near.size() && c < static_cast<std::size_t>(loops.max_candidates);
       ++c) {
    const std::size_t j = near[c].second;
    tries.last_tried[j] = i;
    ++candidates;
    const Eigen::Isometry3d T_bs_j = ctx.T_base_sensor(j);
    const Eigen::Isometry3d init =
        (ctx.graph.nodes[j].T_world_node * T_bs_j).inverse() * (T_i * T_bs_i);  // T_sj_si
    const RegistrationResult reg =
        register_scans(source, loop_cloud(ctx.store, j, pre, loops.voxel_size), init, registration);
    if (!reg.ok() || reg.inlier_ratio < loops.min_inlier_ratio || reg.fitness > loops.max_fitness)
      continue;
    const Eigen::Isometry3d d = init.inverse() * reg.T_target_source;
    if (d.translation().norm() > loops.max_translation ||
        Eigen::AngleAxisd(d.linear()).angle() > loops.max_rotation) {
      continue;
    }
    const Eigen::Isometry3d T_j_i = T_bs_j * reg.T_target_source * T_bs_i.inverse();
    out.push_back(measured_edge(j, i, EdgeKind::loop_closure, T_j_i,
                                right_covariance_of_product(reg.covariance, T_bs_j, T_j_i),
                                sigma_translation, sigma_rotation));
  }
  return out;
}

}  // namespace strata::estimation::detail
