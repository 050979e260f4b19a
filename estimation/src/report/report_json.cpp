// report.json, written by hand: the library has no JSON dependency and the file is small.

#include <cmath>
#include <cstdio>
#include <sstream>
#include <strata/estimation/pose_graph_report.hpp>

namespace strata::estimation {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";  // JSON has no NaN or Inf
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string report_json(const PoseGraphReport& r) {
  std::ostringstream o;
  o << "{\n";
  o << "  \"nodes\": " << r.nodes << ",\n";
  o << "  \"edges\": " << r.edges << ",\n";
  o << "  \"components\": " << r.components << ",\n";
  o << "  \"cost_initial\": " << number(r.cost_initial) << ",\n";
  o << "  \"cost_final\": " << number(r.cost_final) << ",\n";
  o << "  \"se_sync_objective\": " << number(r.se_sync_objective) << ",\n";
  o << "  \"iterations\": " << r.iterations << ",\n";
  o << "  \"solve_seconds\": " << number(r.solve_seconds) << ",\n";
  o << "  \"chi2_fraction_above_95\": " << number(r.chi2_fraction_above_95) << ",\n";
  o << "  \"worst_edges\": [";
  for (std::size_t k = 0; k < r.worst_edges.size(); ++k) {
    const EdgeChi2& e = r.worst_edges[k];
    o << (k ? ",\n" : "\n") << "    {\"from\": " << e.from_id << ", \"to\": " << e.to_id
      << ", \"kind\": \"" << to_string(e.kind) << "\", \"chi2\": " << number(e.chi2) << "}";
  }
  o << (r.worst_edges.empty() ? "]" : "\n  ]");
  if (r.ground_truth_error) {
    o << ",\n  \"ape_rmse_m\": " << number(r.ground_truth_error->ape.rmse);
    o << ",\n  \"rpe_rmse_m\": " << number(r.ground_truth_error->rpe.rmse);
  }
  o << "\n}\n";
  return o.str();
}

}  // namespace strata::estimation
