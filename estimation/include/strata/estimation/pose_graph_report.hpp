#pragma once
/// @file The pose-graph quality report: what a user needs to judge a graph and its solution.

#include <array>
#include <optional>
#include <strata/estimation/pose_graph.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <strata/estimation/position_uncertainty.hpp>
#include <strata/estimation/trajectory_error.hpp>
#include <string>
#include <vector>

namespace strata::estimation {

struct PoseGraphReportParams {
  bool optimize = false;                  ///< Solve the graph first; else judge its own poses.
  PoseGraphSolveParams solve;             ///< Solver settings (their cost model is also the
                                          ///< one cost_initial/cost_final are given in).
  int worst_edges = 10;                   ///< Edges listed by decreasing chi-square [1].
  PositionUncertaintyParams uncertainty;  ///< Sampling of the marginal position uncertainty.
  bool align_se3 = false;                 ///< Umeyama-align the estimate before the APE.
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const PoseGraphReportParams& params);

/// One edge of the worst list.
struct EdgeChi2 {
  std::size_t edge = 0;  ///< Index into PoseGraph::edges.
  int from_id = 0;
  int to_id = 0;
  EdgeKind kind = EdgeKind::odometry;
  double chi2 = 0.0;  ///< e^T Omega e in g2o's error convention (edge_chi2()).
};

struct PoseGraphReport {
  int dimension = 3;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::array<std::size_t, 3> edges_by_kind{};  ///< Indexed by EdgeKind.
  std::size_t components = 0;
  CostModel cost_model = CostModel::mahalanobis;
  bool optimized = false;
  std::optional<SolveStatus> status;  ///< Set when optimized.
  std::string solver_message;
  double cost_initial = 0.0;  ///< Cost of the input poses under cost_model [1].
  double cost_final = 0.0;    ///< Cost of the reported poses (= cost_initial if not optimized).
  int iterations = 0;
  double solve_seconds = 0.0;              ///< [s], 0 if not optimized.
  double se_sync_objective_initial = 0.0;  ///< F at the input poses.
  double se_sync_objective = 0.0;          ///< F at the reported poses.
  int chi2_dof = 6;                        ///< Degrees of freedom per edge (3 in 2D).
  double chi2_quantile_95 = 0.0;           ///< The chi-square 95% quantile for chi2_dof.
  double chi2_quantile_99 = 0.0;
  std::vector<double> edge_chi2;        ///< Per edge, at the reported poses.
  double chi2_fraction_above_95 = 0.0;  ///< Share of edges above the 95% quantile [0, 1].
  double chi2_fraction_above_99 = 0.0;
  std::vector<EdgeChi2> worst_edges;  ///< Decreasing chi2.
  std::vector<NodeUncertainty> uncertainty;
  std::optional<TrajectoryError> ground_truth_error;
  PoseGraph graph;  ///< The reported poses (optimised if asked for).
};

/// Builds the report of `graph`, optimised first if params.optimize. With a ground truth, pose i
/// of it is compared with node i (nodes in id order).
/// @throws std::invalid_argument on an invalid graph or params, or a ground truth whose pose
/// count differs from the node count.
PoseGraphReport make_report(const PoseGraph& graph, const PoseGraphReportParams& params = {},
                            const std::optional<std::vector<Eigen::Isometry3d>>& ground_truth = {});

/// The chi-square quantile for 3 or 6 degrees of freedom at p = 0.95 or 0.99 (standard tables).
/// @throws std::invalid_argument for other arguments.
double chi2_quantile(int dof, double p);

/// report.json: exactly the keys nodes, edges, components, cost_initial, cost_final,
/// se_sync_objective, iterations, solve_seconds, chi2_fraction_above_95, worst_edges (array of
/// {from, to, kind, chi2}), and ape_rmse_m and rpe_rmse_m when a ground truth was given.
std::string report_json(const PoseGraphReport& report);

/// report.html: one self-contained page (inline SVG and CSS, no scripts, no network): the
/// summary, edges by kind, the chi-square distribution, the worst edges, the trajectory from
/// above coloured by error (APE with a ground truth, else the largest chi2 of the node's edges),
/// a residual histogram and the position uncertainty along the trajectory.
std::string report_html(const PoseGraphReport& report);

/// Writes report.json and report.html into `dir` (created if missing), each atomically.
/// @throws std::runtime_error when they cannot be written.
void write_report(const std::string& dir, const PoseGraphReport& report);

}  // namespace strata::estimation
