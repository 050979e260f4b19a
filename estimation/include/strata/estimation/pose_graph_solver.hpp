#pragma once
/// @file Pose-graph optimisation with Ceres: two cost models, chordal initialization, a gauge.

#include <strata/estimation/pose_graph.hpp>
#include <string>
#include <vector>

namespace strata::estimation {

/// What the solver minimises.
enum class CostModel {
  /// The standard 3D pose-graph formulation (Ceres pose_graph_3d): the tangent-space error
  /// mahalanobis_error_3d()/_2d() weighted by the square-root information.
  mahalanobis,
  /// SE-Sync's objective F (Rosen et al., IJRR 2019, Problem 1): Frobenius rotation residuals
  /// and translation residuals with the isotropic weights kappa, tau. Its cost is F / 2.
  chordal,
};

/// "mahalanobis" or "chordal".
const char* to_string(CostModel model);
/// Parses "mahalanobis" or "chordal". @throws std::invalid_argument naming the bad value.
CostModel cost_model_from_string(const std::string& name);

/// Robust loss applied to loop-closure edges only (odometry is trusted).
enum class RobustLoss { none, huber, cauchy };

struct PoseGraphSolveParams {
  CostModel cost = CostModel::mahalanobis;  ///< The objective.
  /// Start from chordal_initialization() instead of the graph's poses.
  bool chordal_initialization = true;
  RobustLoss loop_closure_loss = RobustLoss::none;  ///< On EdgeKind::loop_closure edges.
  double loss_scale = 3.0;   ///< Where the loss bends: residual norm in standard deviations [1].
  int max_iterations = 100;  ///< Levenberg-Marquardt iterations at most.
  /// Stop when an iteration changes the cost by less than this, relatively [1]. The chordal
  /// cost converges linearly near its optimum (Gauss-Newton underestimates the step there), and
  /// 1e-5 leaves F within 5e-5 of its optimum on the SE-Sync benchmarks at half the iterations
  /// of 1e-6.
  double function_tolerance = 1e-5;
  double gradient_tolerance =
      1e-12;  ///< Stop when the max-norm gradient is smaller, relatively [1].
  double parameter_tolerance = 1e-10;  ///< Stop when the step is smaller, relatively [1].
  int num_threads = 1;                 ///< Threads for residual and Jacobian evaluation.
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const PoseGraphSolveParams& params);

/// How a solve ended.
enum class SolveStatus {
  converged,       ///< A tolerance was met.
  max_iterations,  ///< Stopped at max_iterations; the poses are the best found.
  failed,          ///< The solver failed (see message); the poses are the input's.
};

/// "converged", "max_iterations", "failed".
const char* to_string(SolveStatus status);

/// The state after one solver iteration.
struct SolveIteration {
  double cost = 0.0;     ///< Cost after the iteration [1].
  double seconds = 0.0;  ///< Wall time since the call started, initialization included [s].
};

struct PoseGraphSolveResult {
  SolveStatus status = SolveStatus::failed;
  std::string message;                     ///< Ceres' termination message.
  PoseGraph graph;                         ///< The input graph with the optimised poses.
  int iterations = 0;                      ///< Levenberg-Marquardt iterations (successful and not).
  double cost_initial = 0.0;               ///< Cost at the input poses (model and loss of params).
  double cost_after_initialization = 0.0;  ///< Cost where the solver started.
  double cost_final = 0.0;                 ///< Cost at the returned poses.
  double initialization_seconds = 0.0;     ///< Wall time of chordal_initialization() [s].
  double solve_seconds = 0.0;         ///< Wall time of the whole call, initialization included [s].
  std::vector<SolveIteration> trace;  ///< [0] where the solver started, then per successful step.
};

/// Minimises the chosen cost over all poses with Levenberg-Marquardt and a sparse Cholesky
/// factorisation (SuiteSparse CHOLMOD). 3D rotations are unit quaternions on
/// ceres::EigenQuaternionManifold, 2D headings angles on the circle. The first node of every
/// connected component is held fixed (the gauge: the cost does not change when all poses move
/// together, so without a fixed node the normal equations would be singular).
/// @throws std::invalid_argument if validate(graph) or validate(params) fails.
PoseGraphSolveResult optimize_pose_graph(const PoseGraph& graph,
                                         const PoseGraphSolveParams& params = {});

/// The cost the solver would report at the graph's poses: 0.5 sum rho(||r||^2) with the model
/// and loss of `params`. @throws std::invalid_argument as optimize_pose_graph().
double pose_graph_cost(const PoseGraph& graph, const PoseGraphSolveParams& params = {});

}  // namespace strata::estimation
