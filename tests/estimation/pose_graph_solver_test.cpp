#include <gtest/gtest.h>

#include <strata/estimation/chordal_initialization.hpp>
#include <strata/estimation/graph_components.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <strata/estimation/se_sync_objective.hpp>

#include "estimation/synthetic_graphs.hpp"

namespace strata::estimation {
namespace {

class SolverOnExactGraph : public ::testing::TestWithParam<std::tuple<int, CostModel>> {};

TEST_P(SolverOnExactGraph, RecoversTheTruthFromPerturbedPoses) {
  const auto [dim, model] = GetParam();
  const test::SyntheticGraph s = test::make_graph(dim, 60, 20, 0.3, 0.15);
  PoseGraphSolveParams p;
  p.cost = model;
  p.chordal_initialization = false;  // the solver alone, from the perturbed poses
  p.function_tolerance = 1e-14;
  p.parameter_tolerance = 1e-14;
  const PoseGraphSolveResult r = optimize_pose_graph(s.graph, p);
  EXPECT_NE(r.status, SolveStatus::failed) << r.message;
  EXPECT_GT(r.cost_initial, 1.0);
  EXPECT_LT(r.cost_final, 1e-14);
  EXPECT_GT(r.iterations, 0);
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    test::expect_pose_near(r.graph.nodes[i].T_world_node, s.truth[i], 1e-6, 1e-6);
  }
  EXPECT_TRUE(
      r.graph.nodes[0].T_world_node.isApprox(s.graph.nodes[0].T_world_node, 0.0));  // the gauge
}

INSTANTIATE_TEST_SUITE_P(Models, SolverOnExactGraph,
                         ::testing::Combine(::testing::Values(2, 3),
                                            ::testing::Values(CostModel::mahalanobis,
                                                              CostModel::chordal)));

TEST(ChordalInitialization, IsExactOnNoiselessMeasurements) {
  for (int dim : {2, 3}) {
    // Rotations far from the truth: the relaxation needs no initial guess.
    const test::SyntheticGraph s = test::make_graph(dim, 50, 15, 5.0, 2.0);
    const std::vector<Eigen::Isometry3d> poses = chordal_initialization(s.graph);
    for (std::size_t i = 0; i < poses.size(); ++i)
      test::expect_pose_near(poses[i], s.truth[i], 1e-9, 1e-8);
  }
}

TEST(ChordalInitialization, LowersTheObjectiveOnNoisyMeasurements) {
  test::SyntheticGraph s = test::make_graph(3, 80, 30, 1.0, 0.5);
  std::mt19937 rng(11);
  for (PoseGraphEdge& e : s.graph.edges)
    e.T_from_to = test::perturb(e.T_from_to, 3, 0.05, 0.02, rng);
  PoseGraph init = s.graph;
  const std::vector<Eigen::Isometry3d> poses = chordal_initialization(s.graph);
  for (std::size_t i = 0; i < poses.size(); ++i) init.nodes[i].T_world_node = poses[i];
  EXPECT_LT(se_sync_objective(init), 0.01 * se_sync_objective(s.graph));
}

TEST(PoseGraphSolver, HuberOnLoopClosuresResistsAWrongClosure) {
  test::SyntheticGraph s = test::make_graph(2, 40, 15, 0.0, 0.0);
  PoseGraphEdge bad = s.graph.edges.back();
  bad.T_from_to = planar_pose(5.0, -4.0, 1.0) * bad.T_from_to;  // a false loop closure
  s.graph.edges.push_back(bad);
  auto worst_error = [&](RobustLoss loss) {
    PoseGraphSolveParams p;
    p.loop_closure_loss = loss;
    const PoseGraphSolveResult r = optimize_pose_graph(s.graph, p);
    double e = 0.0;
    for (std::size_t i = 0; i < s.truth.size(); ++i) {
      e = std::max(e,
                   (r.graph.nodes[i].T_world_node.translation() - s.truth[i].translation()).norm());
    }
    return e;
  };
  const double plain = worst_error(RobustLoss::none);
  const double huber = worst_error(RobustLoss::huber);
  const double cauchy = worst_error(RobustLoss::cauchy);
  EXPECT_GT(plain, 0.05);
  EXPECT_LT(huber, 0.5 * plain);
  EXPECT_LT(cauchy, 0.1 * plain);
}

TEST(PoseGraphSolver, EveryComponentKeepsItsGauge) {
  test::SyntheticGraph a = test::make_graph(3, 10, 2, 0.2, 0.1, 1);
  const test::SyntheticGraph b = test::make_graph(3, 10, 2, 0.2, 0.1, 2);
  PoseGraph g = a.graph;
  for (const PoseGraphNode& n : b.graph.nodes) g.nodes.push_back({n.id + 100, n.T_world_node});
  for (PoseGraphEdge e : b.graph.edges) {
    e.from += 10;
    e.to += 10;
    g.edges.push_back(e);
  }
  g.nodes.push_back({500, planar_pose(3, 4, 0)});  // isolated
  EXPECT_EQ(connected_components(g).count(), 3u);
  const PoseGraphSolveResult r = optimize_pose_graph(g);
  EXPECT_EQ(r.status, SolveStatus::converged) << r.message;
  EXPECT_TRUE(r.graph.nodes[10].T_world_node.isApprox(g.nodes[10].T_world_node, 0.0));
  EXPECT_TRUE(r.graph.nodes[20].T_world_node.isApprox(g.nodes[20].T_world_node, 0.0));
  EXPECT_LT(r.cost_final, 1e-12);
}

TEST(PoseGraphSolver, RejectsBadInput) {
  test::SyntheticGraph s = test::make_graph(3, 5, 0, 0.0, 0.0);
  PoseGraphSolveParams p;
  p.num_threads = 0;
  EXPECT_THROW(optimize_pose_graph(s.graph, p), std::invalid_argument);
  s.graph.edges[0].to = 99;
  EXPECT_THROW(optimize_pose_graph(s.graph), std::invalid_argument);
  EXPECT_THROW(cost_model_from_string("euclid"), std::invalid_argument);
  EXPECT_EQ(cost_model_from_string("chordal"), CostModel::chordal);
}

}  // namespace
}  // namespace strata::estimation
