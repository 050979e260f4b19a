#include <chrono>
#include <cmath>
#include <stdexcept>
#include <strata/estimation/chordal_initialization.hpp>
#include <strata/estimation/pose_graph_solver.hpp>

#include "ceres_graph.hpp"

namespace strata::estimation {

const char* to_string(CostModel model) {
  return model == CostModel::chordal ? "chordal" : "mahalanobis";
}

CostModel cost_model_from_string(const std::string& name) {
  if (name == "mahalanobis") return CostModel::mahalanobis;
  if (name == "chordal") return CostModel::chordal;
  throw std::invalid_argument("cost model must be 'mahalanobis' or 'chordal', got '" + name + "'");
}

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::converged:
      return "converged";
    case SolveStatus::max_iterations:
      return "max_iterations";
    case SolveStatus::failed:
      return "failed";
  }
  return "unknown";
}

std::string validate(const PoseGraphSolveParams& p) {
  if (!(p.loss_scale > 0.0) || !std::isfinite(p.loss_scale)) {
    return "loss_scale must be finite and > 0, got " + std::to_string(p.loss_scale);
  }
  if (p.max_iterations < 0)
    return "max_iterations must be >= 0, got " + std::to_string(p.max_iterations);
  if (!(p.function_tolerance >= 0.0)) return "function_tolerance must be >= 0";
  if (!(p.gradient_tolerance >= 0.0)) return "gradient_tolerance must be >= 0";
  if (!(p.parameter_tolerance >= 0.0)) return "parameter_tolerance must be >= 0";
  if (p.num_threads < 1) return "num_threads must be >= 1, got " + std::to_string(p.num_threads);
  return {};
}

namespace {

void check(const PoseGraph& graph, const PoseGraphSolveParams& params, const char* fn) {
  if (std::string err = validate(graph); !err.empty()) {
    throw std::invalid_argument(std::string(fn) + ": " + err);
  }
  if (std::string err = validate(params); !err.empty()) {
    throw std::invalid_argument(std::string(fn) + ": " + err);
  }
}

ceres::Solver::Options solver_options(const PoseGraphSolveParams& p) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  o.max_num_iterations = p.max_iterations;
  o.function_tolerance = p.function_tolerance;
  o.gradient_tolerance = p.gradient_tolerance;
  o.parameter_tolerance = p.parameter_tolerance;
  o.num_threads = p.num_threads;
  o.logging_type = ceres::SILENT;
  return o;
}

}  // namespace

PoseGraphSolveResult optimize_pose_graph(const PoseGraph& graph,
                                         const PoseGraphSolveParams& params) {
  check(graph, params, "optimize_pose_graph");
  const auto t0 = std::chrono::steady_clock::now();
  PoseGraphSolveResult result;
  result.graph = graph;
  detail::CeresGraph cg(graph, params.cost, params.loop_closure_loss, params.loss_scale);
  result.cost_initial = cg.cost();
  if (params.chordal_initialization && !graph.edges.empty()) {
    cg.set_poses(chordal_initialization(graph));
  }
  const auto t1 = std::chrono::steady_clock::now();
  result.initialization_seconds = std::chrono::duration<double>(t1 - t0).count();

  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(params), &cg.problem(), &summary);
  result.message = summary.message;
  result.iterations = static_cast<int>(summary.iterations.size()) - 1;  // [0] is the start
  result.cost_after_initialization = summary.initial_cost;
  for (const ceres::IterationSummary& it : summary.iterations) {
    if (it.step_is_successful || it.iteration == 0) {
      result.trace.push_back(
          {it.cost, result.initialization_seconds + it.cumulative_time_in_seconds});
    }
  }
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
      result.status = SolveStatus::converged;
      break;
    case ceres::NO_CONVERGENCE:
      result.status = SolveStatus::max_iterations;
      break;
    default:
      result.status = SolveStatus::failed;
  }
  if (result.status == SolveStatus::failed) {
    result.cost_final = result.cost_initial;  // the input poses are returned unchanged
  } else {
    cg.get_poses(result.graph);
    result.cost_final = summary.final_cost;
  }
  if (result.iterations < 0) result.iterations = 0;
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

double pose_graph_cost(const PoseGraph& graph, const PoseGraphSolveParams& params) {
  check(graph, params, "pose_graph_cost");
  detail::CeresGraph cg(graph, params.cost, params.loop_closure_loss, params.loss_scale);
  return cg.cost();
}

}  // namespace strata::estimation
