#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <strata/data/atomic_file.hpp>
#include <strata/estimation/pose_graph_report.hpp>

#include "estimation/synthetic_graphs.hpp"
#include "test_support.hpp"

namespace strata::estimation {
namespace {

std::set<std::string> top_level_keys(const std::string& json) {
  std::set<std::string> keys;
  const std::regex key("\n  \"([a-z0-9_]+)\":");  // the writer puts top-level keys at two spaces
  for (auto it = std::sregex_iterator(json.begin(), json.end(), key); it != std::sregex_iterator();
       ++it) {
    keys.insert((*it)[1]);
  }
  return keys;
}

TEST(PoseGraphReport, OptimisedReportWithGroundTruth) {
  test::SyntheticGraph s = test::make_graph(3, 40, 10, 0.3, 0.1);
  PoseGraphReportParams p;
  p.optimize = true;
  p.uncertainty.max_nodes = 10;
  const PoseGraphReport r = make_report(s.graph, p, s.truth);
  EXPECT_EQ(r.nodes, 40u);
  EXPECT_EQ(r.edges, 49u);
  EXPECT_EQ(r.edges_by_kind[0], 39u);
  EXPECT_EQ(r.edges_by_kind[2], 10u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_GT(r.cost_initial, r.cost_final);
  EXPECT_LT(r.se_sync_objective, 1e-12);
  EXPECT_EQ(r.worst_edges.size(), 10u);
  EXPECT_GE(r.worst_edges.front().chi2, r.worst_edges.back().chi2);
  ASSERT_TRUE(r.ground_truth_error);
  EXPECT_LT(r.ground_truth_error->ape.rmse, 1e-6);
  ASSERT_EQ(r.uncertainty.size(), 10u);
  EXPECT_EQ(r.uncertainty.front().sigma_position, 0.0);  // the gauge node
  EXPECT_GT(r.uncertainty.back().sigma_position,
            r.uncertainty[1].sigma_position);  // grows along the walk

  const std::string json = report_json(r);
  const std::set<std::string> want = {"nodes",        "edges",         "components",
                                      "cost_initial", "cost_final",    "se_sync_objective",
                                      "iterations",   "solve_seconds", "chi2_fraction_above_95",
                                      "worst_edges",  "ape_rmse_m",    "rpe_rmse_m"};
  EXPECT_EQ(top_level_keys(json), want);
  const std::string html = report_html(r);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_GE(std::count(html.begin(), html.end(), '<'), 100);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(std::regex_replace(html, std::regex("http://www.w3.org/2000/svg"), "").find("http"),
            std::string::npos)
      << "the page must open offline";
}

TEST(PoseGraphReport, WithoutGroundTruthOrOptimisation) {
  const test::SyntheticGraph s = test::make_graph(2, 20, 4, 0.2, 0.1);
  const PoseGraphReport r = make_report(s.graph);
  EXPECT_FALSE(r.optimized);
  EXPECT_EQ(r.cost_initial, r.cost_final);
  EXPECT_EQ(r.chi2_dof, 3);
  EXPECT_GT(r.chi2_fraction_above_95, 0.0);  // perturbed poses do not fit their measurements
  const std::set<std::string> keys = top_level_keys(report_json(r));
  EXPECT_EQ(keys.count("ape_rmse_m"), 0u);
  EXPECT_EQ(keys.size(), 10u);
  const auto dir = test::temp_dir("report");
  write_report((dir / "out").string(), r);
  EXPECT_EQ(data::read_file((dir / "out" / "report.json").string()), report_json(r));
  EXPECT_FALSE(data::read_file((dir / "out" / "report.html").string()).empty());
  EXPECT_THROW(make_report(s.graph, {}, std::vector<Eigen::Isometry3d>(3)), std::invalid_argument);
}

// Edges that fit exactly beside one that does not (the graph of a short mapping run): the
// histogram's axis shrinks to the exact ones, and the misfit must still land in its last bin.
TEST(PoseGraphReport, HtmlOfEdgesThatFitExactlyAndOneThatDoesNot) {
  test::SyntheticGraph s = test::make_graph(3, 3, 0, 0.0, 0.0);
  ASSERT_EQ(s.graph.edges.size(), 2u);
  for (std::size_t k = 0; k < s.graph.nodes.size(); ++k) s.graph.nodes[k].T_world_node = s.truth[k];
  PoseGraphEdge e = s.graph.edges[1];
  e.T_from_to.translation() += Eigen::Vector3d(0.5, 0.0, 0.0);
  s.graph.edges.push_back(e);
  const PoseGraphReport r = make_report(s.graph);
  EXPECT_LT(r.edge_chi2[0], 1e-12);
  EXPECT_GT(r.edge_chi2[2], 1.0);
  EXPECT_NE(report_html(r).find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace strata::estimation
