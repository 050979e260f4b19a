// report.html: one self-contained page, readable offline.

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <strata/estimation/pose_graph_report.hpp>

#include "svg_plots.hpp"

namespace strata::estimation {
namespace {

using detail::html_escape;

std::string num(double v, const char* f = "%.6g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void row(std::ostringstream& o, const std::string& k, const std::string& v) {
  o << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>\n";
}

void summary_table(std::ostringstream& o, const PoseGraphReport& r) {
  o << "<h2>Summary</h2>\n<table>\n";
  row(o, "dimension", r.dimension == 2 ? "2D (SE(2))" : "3D (SE(3))");
  row(o, "nodes", std::to_string(r.nodes));
  row(o, "edges", std::to_string(r.edges));
  for (EdgeKind k : {EdgeKind::odometry, EdgeKind::registration, EdgeKind::loop_closure}) {
    row(o, std::string("  ") + to_string(k),
        std::to_string(r.edges_by_kind[static_cast<std::size_t>(k)]));
  }
  row(o, "connected components", std::to_string(r.components));
  row(o, "cost model", to_string(r.cost_model));
  row(o, "optimized", r.optimized ? "yes" : "no (the graph's own poses)");
  if (r.status)
    row(o, "solver status", std::string(to_string(*r.status)) + ": " + r.solver_message);
  row(o, "cost initial", num(r.cost_initial));
  row(o, "cost final", num(r.cost_final));
  row(o, "iterations", std::to_string(r.iterations));
  row(o, "solve time [s]", num(r.solve_seconds, "%.3f"));
  row(o, "SE-Sync objective F initial", num(r.se_sync_objective_initial));
  row(o, "SE-Sync objective F", num(r.se_sync_objective));
  o << "</table>\n<p class=\"note\">F is Problem 1 of Rosen et al., IJRR 2019 (no factor 1/2), "
       "with "
       "kappa and tau from each edge's information, so it compares with SE-Sync's published "
       "optima. "
       "The costs are 0.5 sum of squared whitened residuals of the cost model.</p>\n";
}

void chi2_section(std::ostringstream& o, const PoseGraphReport& r) {
  o << "<h2>Edge residuals against chi-square</h2>\n<table>\n";
  row(o, "degrees of freedom", std::to_string(r.chi2_dof));
  row(o, "share above the 95% quantile (" + num(r.chi2_quantile_95, "%.3f") + ")",
      num(100.0 * r.chi2_fraction_above_95, "%.2f") + " % (5 % expected)");
  row(o, "share above the 99% quantile (" + num(r.chi2_quantile_99, "%.3f") + ")",
      num(100.0 * r.chi2_fraction_above_99, "%.2f") + " % (1 % expected)");
  o << "</table>\n<p class=\"note\">chi2 = e<sup>T</sup> &Omega; e with g2o's error e "
       "(translation; "
       "quaternion vector part), the convention the information matrices belong to.</p>\n";
  o << detail::svg_chi2_histogram(r.edge_chi2, r.chi2_dof, r.chi2_quantile_95, r.chi2_quantile_99);
  o << "<h2>Worst "
       "edges</h2>\n<table>\n<tr><th>from</th><th>to</th><th>kind</th><th>chi2</th></tr>\n";
  for (const EdgeChi2& e : r.worst_edges) {
    o << "<tr><td>" << e.from_id << "</td><td>" << e.to_id << "</td><td>" << to_string(e.kind)
      << "</td><td>" << num(e.chi2) << "</td></tr>\n";
  }
  o << "</table>\n";
}

void trajectory_section(std::ostringstream& o, const PoseGraphReport& r) {
  std::vector<Eigen::Vector2d> xy;
  for (const PoseGraphNode& n : r.graph.nodes) xy.push_back(n.T_world_node.translation().head<2>());
  std::vector<double> value(r.nodes, 0.0);
  std::string label;
  if (r.ground_truth_error) {
    value = r.ground_truth_error->ape_per_pose;
    label = "APE [m]";
  } else {  // the worst edge at each node
    for (std::size_t k = 0; k < r.graph.edges.size(); ++k) {
      const PoseGraphEdge& e = r.graph.edges[k];
      value[e.from] = std::max(value[e.from], r.edge_chi2[k]);
      value[e.to] = std::max(value[e.to], r.edge_chi2[k]);
    }
    label = "max edge chi2";
  }
  std::vector<std::pair<std::size_t, std::size_t>> extra;
  for (const PoseGraphEdge& e : r.graph.edges) {
    if (e.kind != EdgeKind::odometry) extra.emplace_back(e.from, e.to);
  }
  o << "<h2>Trajectory from above</h2>\n<p class=\"note\">Consecutive nodes joined, coloured by "
    << html_escape(label) << "; grey: loop closures and registration edges.</p>\n";
  o << detail::svg_trajectory(xy, value, extra, label);
  if (r.ground_truth_error) {
    const TrajectoryError& g = *r.ground_truth_error;
    o << "<h2>Error against the ground truth</h2>\n<table>\n"
         "<tr><th></th><th>RMSE [m]</th><th>mean [m]</th><th>median [m]</th><th>max "
         "[m]</th></tr>\n";
    for (const auto& [name, s] : {std::pair<const char*, ErrorStats>{"APE (translation)", g.ape},
                                  {"RPE (consecutive poses)", g.rpe}}) {
      o << "<tr><th>" << name << "</th><td>" << num(s.rmse) << "</td><td>" << num(s.mean)
        << "</td><td>" << num(s.median) << "</td><td>" << num(s.max) << "</td></tr>\n";
    }
    o << "</table>\n";
  }
}

void uncertainty_section(std::ostringstream& o, const PoseGraphReport& r) {
  std::vector<double> x, y;
  for (const NodeUncertainty& u : r.uncertainty) {
    x.push_back(static_cast<double>(u.node));
    y.push_back(u.sigma_position);
  }
  o << "<h2>Marginal position uncertainty along the trajectory</h2>\n<p class=\"note\">sqrt(trace "
       "&Sigma;<sub>tt</sub>) of "
    << r.uncertainty.size()
    << " sampled nodes: the inverse Gauss-Newton "
       "Hessian of the mahalanobis model at these poses, relative to the fixed first node.</p>\n";
  o << detail::svg_line_plot(x, y, "node index", "sigma position [m]");
}

}  // namespace

std::string report_html(const PoseGraphReport& r) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<title>strata pose-graph report</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:960px;margin:2em auto;color:#222}\n"
       "table{border-collapse:collapse;margin:0.5em 0}th,td{border:1px solid #ccc;padding:3px 8px;"
       "text-align:left}th{background:#f3f3f3}.note{color:#555;font-size:90%}svg{display:block;"
       "margin:0.5em 0}\n"
       "</style></head><body>\n<h1>Pose-graph report</h1>\n";
  summary_table(o, r);
  chi2_section(o, r);
  trajectory_section(o, r);
  uncertainty_section(o, r);
  o << "</body></html>\n";
  return o.str();
}

}  // namespace strata::estimation
