#include <algorithm>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/estimation/edge_residuals.hpp>
#include <strata/estimation/graph_components.hpp>
#include <strata/estimation/pose_graph_report.hpp>
#include <strata/estimation/se_sync_objective.hpp>

namespace strata::estimation {

std::string validate(const PoseGraphReportParams& params) {
  if (std::string err = validate(params.solve); !err.empty()) return "solve: " + err;
  if (std::string err = validate(params.uncertainty); !err.empty()) return "uncertainty: " + err;
  if (params.worst_edges < 0)
    return "worst_edges must be >= 0, got " + std::to_string(params.worst_edges);
  return {};
}

double chi2_quantile(int dof, double p) {
  // Upper-tail critical values of the chi-square distribution (e.g. NIST/SEMATECH e-Handbook of
  // Statistical Methods, table 1.3.6.7.4).
  if (dof == 3 && p == 0.95) return 7.814728;
  if (dof == 3 && p == 0.99) return 11.344867;
  if (dof == 6 && p == 0.95) return 12.591587;
  if (dof == 6 && p == 0.99) return 16.811894;
  throw std::invalid_argument("chi2_quantile: only dof 3 or 6 and p 0.95 or 0.99, got dof " +
                              std::to_string(dof) + ", p " + std::to_string(p));
}

namespace {

// Per-edge chi-square at the reported poses, the shares above the quantiles, the worst edges.
void add_chi2(PoseGraphReport& r, int worst_edges) {
  r.chi2_dof = pose_dof(r.graph);
  r.chi2_quantile_95 = chi2_quantile(r.chi2_dof, 0.95);
  r.chi2_quantile_99 = chi2_quantile(r.chi2_dof, 0.99);
  std::size_t above95 = 0, above99 = 0;
  for (const PoseGraphEdge& e : r.graph.edges) {
    const double c = edge_chi2(r.graph, e);
    r.edge_chi2.push_back(c);
    above95 += c > r.chi2_quantile_95;
    above99 += c > r.chi2_quantile_99;
  }
  if (r.edges > 0) {
    r.chi2_fraction_above_95 = static_cast<double>(above95) / static_cast<double>(r.edges);
    r.chi2_fraction_above_99 = static_cast<double>(above99) / static_cast<double>(r.edges);
  }
  std::vector<std::size_t> order(r.edges);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t worst = std::min(order.size(), static_cast<std::size_t>(worst_edges));
  std::partial_sort(order.begin(), order.begin() + static_cast<long>(worst), order.end(),
                    [&](std::size_t a, std::size_t b) { return r.edge_chi2[a] > r.edge_chi2[b]; });
  for (std::size_t k = 0; k < worst; ++k) {
    const PoseGraphEdge& e = r.graph.edges[order[k]];
    r.worst_edges.push_back({order[k], r.graph.nodes[e.from].id, r.graph.nodes[e.to].id, e.kind,
                             r.edge_chi2[order[k]]});
  }
}

}  // namespace

PoseGraphReport make_report(const PoseGraph& graph, const PoseGraphReportParams& params,
                            const std::optional<std::vector<Eigen::Isometry3d>>& ground_truth) {
  if (std::string err = validate(graph); !err.empty())
    throw std::invalid_argument("make_report: " + err);
  if (std::string err = validate(params); !err.empty())
    throw std::invalid_argument("make_report: " + err);
  if (ground_truth && ground_truth->size() != graph.nodes.size()) {
    throw std::invalid_argument("make_report: the ground truth has " +
                                std::to_string(ground_truth->size()) + " poses, the graph " +
                                std::to_string(graph.nodes.size()) + " nodes");
  }
  PoseGraphReport r;
  r.dimension = graph.dimension;
  r.nodes = graph.nodes.size();
  r.edges = graph.edges.size();
  for (const PoseGraphEdge& e : graph.edges) ++r.edges_by_kind[static_cast<std::size_t>(e.kind)];
  r.components = connected_components(graph).count();
  r.cost_model = params.solve.cost;
  r.se_sync_objective_initial = se_sync_objective(graph);
  if (params.optimize) {
    PoseGraphSolveResult s = optimize_pose_graph(graph, params.solve);
    r.optimized = true;
    r.status = s.status;
    r.solver_message = s.message;
    r.cost_initial = s.cost_initial;
    r.cost_final = s.cost_final;
    r.iterations = s.iterations;
    r.solve_seconds = s.solve_seconds;
    r.graph = std::move(s.graph);
  } else {
    r.cost_initial = r.cost_final = pose_graph_cost(graph, params.solve);
    r.graph = graph;
  }
  r.se_sync_objective = se_sync_objective(r.graph);

  add_chi2(r, params.worst_edges);
  r.uncertainty = position_uncertainty(r.graph, params.uncertainty);
  if (ground_truth) {
    std::vector<Eigen::Isometry3d> estimate;
    for (const PoseGraphNode& n : r.graph.nodes) estimate.push_back(n.T_world_node);
    r.ground_truth_error = trajectory_error(estimate, *ground_truth, {params.align_se3});
  }
  return r;
}

void write_report(const std::string& dir, const PoseGraphReport& report) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("write_report: cannot create " + dir + ": " + ec.message());
  const std::filesystem::path d(dir);
  data::write_file_atomically((d / "report.json").string(), report_json(report));
  data::write_file_atomically((d / "report.html").string(), report_html(report));
}

}  // namespace strata::estimation
