// The SE-Sync benchmark graphs (../shared/data/se_sync_pose_graphs): the chordal model reaches
// the published optima of F; the mahalanobis model reaches its own optimum from the file.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <strata/estimation/g2o_io.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <strata/estimation/se_sync_objective.hpp>

#include "test_support.hpp"

namespace strata::estimation {
namespace {

struct Benchmark {
  const char* file;
  double published_F;  ///< Rosen et al., IJRR 2019, Tables 1 and 2 (4 significant digits).
};

std::ostream& operator<<(std::ostream& o, const Benchmark& b) { return o << b.file; }

class SeSyncBenchmark : public ::testing::TestWithParam<Benchmark> {
 protected:
  void SetUp() override {
    const auto dir = test::shared_data("se_sync_pose_graphs");
    if (!dir) GTEST_SKIP() << test::missing_data_message("se_sync_pose_graphs");
    graph_ = read_g2o(*dir + "/" + GetParam().file);
  }
  PoseGraph graph_;
};

TEST_P(SeSyncBenchmark, ChordalModelReachesThePublishedOptimum) {
  PoseGraphSolveParams p;
  p.cost = CostModel::chordal;
  const PoseGraphSolveResult r = optimize_pose_graph(graph_, p);  // from the file's poses
  ASSERT_NE(r.status, SolveStatus::failed) << r.message;
  const double F = se_sync_objective(r.graph);
  EXPECT_NEAR(F, GetParam().published_F, 0.005 * GetParam().published_F);
  EXPECT_NEAR(2.0 * r.cost_final, F, 1e-9 * F);  // the chordal cost is F / 2
  // Only 4 digits are published, and no solution is below the optimum.
  EXPECT_GT(F, GetParam().published_F * (1.0 - 5e-4));
}

TEST_P(SeSyncBenchmark, ChordalModelWithoutChordalInitializationReachesItToo) {
  if (graph_.dimension == 3 && graph_.nodes.size() > 2000) {
    GTEST_SKIP() << "large 3D graph: the uninitialised solve takes seconds (see pose_graph_bench)";
  }
  PoseGraphSolveParams p;
  p.cost = CostModel::chordal;
  p.chordal_initialization = false;  // Levenberg-Marquardt from the file's own poses
  const PoseGraphSolveResult r = optimize_pose_graph(graph_, p);
  ASSERT_NE(r.status, SolveStatus::failed) << r.message;
  EXPECT_NEAR(se_sync_objective(r.graph), GetParam().published_F, 0.005 * GetParam().published_F);
}

TEST_P(SeSyncBenchmark, MahalanobisModelFromTheFileIsNoWorseThanFromTheChordalOptimum) {
  PoseGraphSolveParams chordal;
  chordal.cost = CostModel::chordal;
  const PoseGraph at_chordal_optimum = optimize_pose_graph(graph_, chordal).graph;
  PoseGraphSolveParams p;
  p.function_tolerance = 1e-9;  // the mahalanobis cost converges fast; compare tight optima
  const PoseGraphSolveResult from_file = optimize_pose_graph(graph_, p);
  p.chordal_initialization = false;
  const PoseGraphSolveResult from_chordal = optimize_pose_graph(at_chordal_optimum, p);
  ASSERT_NE(from_file.status, SolveStatus::failed) << from_file.message;
  ASSERT_NE(from_chordal.status, SolveStatus::failed) << from_chordal.message;
  EXPECT_LE(from_file.cost_final, from_chordal.cost_final * (1.0 + 1e-6));
  EXPECT_LT(from_file.cost_final, 0.2 * from_file.cost_initial);  // it did optimise
}

INSTANTIATE_TEST_SUITE_P(
    Graphs, SeSyncBenchmark,
    ::testing::Values(Benchmark{"sphere2500.g2o", 1.687e3}, Benchmark{"torus3D.g2o", 2.423e4},
                      Benchmark{"parking-garage.g2o", 1.263e0}, Benchmark{"intel.g2o", 5.235e1},
                      // edges only: the guess is a spanning tree
                      Benchmark{"CSAIL.g2o", 3.170e1}, Benchmark{"manhattan.g2o", 6.432e3}),
    [](const auto& param_info) {
      std::string n = param_info.param.file;
      n = n.substr(0, n.find('.'));
      n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
      return n;
    });

// SE-Sync's verification (Rosen et al., IJRR 2019, sec. 4.2 and Theorem 7): write F(X) =
// tr(X M X^T) with X = [t_1 .. t_n | R_1 .. R_n]; at a critical point X M = X Lambda with Lambda =
// blockdiag(0, Lambda_1 .. Lambda_n), Lambda_i = sym(R_i^T (X M)_i). If S = M - Lambda is
// positive semidefinite, X is a global optimum. Dense, so for small graphs only.
double certificate_min_eigenvalue(const PoseGraph& g) {
  const int d = 3;
  const int n = static_cast<int>(g.nodes.size());
  const int N = n + d * n;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N, N);
  for (const PoseGraphEdge& e : g.edges) {
    const SeSyncWeights w = se_sync_weights(e, d);
    const int i = static_cast<int>(e.from), j = static_cast<int>(e.to);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, d);
    A.block(n + d * j, 0, d, d).setIdentity();
    A.block(n + d * i, 0, d, d) = -e.T_from_to.linear();
    Eigen::VectorXd b = Eigen::VectorXd::Zero(N);
    b(j) = 1.0;
    b(i) = -1.0;
    b.segment(n + d * i, d) = -e.T_from_to.translation();
    M += w.kappa * A * A.transpose() + w.tau * b * b.transpose();
  }
  Eigen::MatrixXd X(d, N);
  for (int i = 0; i < n; ++i) {
    X.col(i) = g.nodes[i].T_world_node.translation();
    X.block(0, n + d * i, d, d) = g.nodes[i].T_world_node.linear();
  }
  const Eigen::MatrixXd XM = X * M;
  Eigen::MatrixXd S = M;
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d P =
        X.block(0, n + d * i, d, d).transpose() * XM.block(0, n + d * i, d, d);
    S.block(n + d * i, n + d * i, d, d) -= 0.5 * (P + P.transpose());
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly)
             .eigenvalues()(0) /
         M.diagonal().maxCoeff();
}

// smallGrid3D has no published optimum: certify the chordal model's solution instead.
TEST(SeSyncCertificate, SmallGrid3dChordalSolutionIsCertifiedGloballyOptimal) {
  const auto dir = test::shared_data("se_sync_pose_graphs");
  if (!dir) GTEST_SKIP() << test::missing_data_message("se_sync_pose_graphs");
  const PoseGraph g = read_g2o(*dir + "/smallGrid3D.g2o");
  PoseGraphSolveParams p;
  p.cost = CostModel::chordal;
  const PoseGraphSolveResult coarse = optimize_pose_graph(g, p);  // the default tolerance
  p.function_tolerance = p.parameter_tolerance = p.gradient_tolerance = 1e-15;
  p.max_iterations = 1000;
  const PoseGraphSolveResult r = optimize_pose_graph(g, p);
  ASSERT_NE(r.status, SolveStatus::failed) << r.message;
  const double lambda_min = certificate_min_eigenvalue(r.graph);
  EXPECT_GT(lambda_min, -1e-9) << "not certified: lambda_min(S) / max(M_ii) = " << lambda_min;
  const double F_star = se_sync_objective(r.graph);
  EXPECT_NEAR(se_sync_objective(coarse.graph), F_star, 0.005 * F_star);
  // A far-from-optimal point fails the certificate, so the check can fail.
  EXPECT_LT(certificate_min_eigenvalue(g), -1e-6);
}

}  // namespace
}  // namespace strata::estimation
