#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <stdexcept>
#include <strata/estimation/chordal_initialization.hpp>
#include <strata/estimation/graph_components.hpp>
#include <strata/estimation/se_sync_objective.hpp>

namespace strata::estimation {
namespace {

// Normal equations H x = b of a block least-squares problem whose unknown per free node is a
// D-vector, assembled from triplets. Fixed (gauge) nodes have no column.
template <int D>
struct BlockSystem {
  using MatD = Eigen::Matrix<double, D, D>;
  std::vector<int> column;  // per node: first unknown, or -1 when the node is fixed
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd b;

  BlockSystem(const std::vector<bool>& fixed, int rhs) {
    int next = 0;
    for (bool f : fixed) {
      column.push_back(f ? -1 : next);
      if (!f) next += D;
    }
    b = Eigen::MatrixXd::Zero(next, rhs);
  }
  void add(int row_node, int col_node, const MatD& block) {
    const int r = column[row_node], c = column[col_node];
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) {
        if (block(i, j) != 0.0) triplets.emplace_back(r + i, c + j, block(i, j));
      }
    }
  }
  Eigen::MatrixXd solve() const {
    Eigen::SparseMatrix<double> H(b.rows(), b.rows());
    H.setFromTriplets(triplets.begin(), triplets.end());  // duplicates are summed
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
    if (ldlt.info() != Eigen::Success) {
      throw std::runtime_error("chordal_initialization: sparse factorisation failed");
    }
    return ldlt.solve(b);
  }
};

// Residual x_j - A x_i - c (D-vectors), weight w, added to the normal equations.
template <int D>
void add_relative(BlockSystem<D>& s, int i, int j, const Eigen::Matrix<double, D, D>& A,
                  const Eigen::Matrix<double, D, Eigen::Dynamic>& c, double w,
                  const Eigen::Matrix<double, D, Eigen::Dynamic>& x_i_fixed,
                  const Eigen::Matrix<double, D, Eigen::Dynamic>& x_j_fixed) {
  using MatD = Eigen::Matrix<double, D, D>;
  const bool fi = s.column[i] < 0, fj = s.column[j] < 0;
  if (!fi) s.add(i, i, w * A.transpose() * A);
  if (!fj) s.add(j, j, w * MatD::Identity());
  if (!fi && !fj) {
    s.add(i, j, -w * A.transpose());
    s.add(j, i, -w * A);
  }
  // Known part k of the residual: r = x_j - A x_i - c with the fixed unknowns substituted.
  Eigen::Matrix<double, D, Eigen::Dynamic> k = -c;
  if (fi) k -= A * x_i_fixed;
  if (fj) k += x_j_fixed;
  // Setting the gradient of w ||B x + k||^2 to zero gives H x = -w B^T k with B_i = -A, B_j = I.
  if (!fj) s.b.template middleRows<D>(s.column[j]) -= w * k;
  if (!fi) s.b.template middleRows<D>(s.column[i]) += w * A.transpose() * k;
}

template <int D>
Eigen::Matrix<double, D, D> rotation_block(const Eigen::Isometry3d& T) {
  return T.linear().topLeftCorner<D, D>();
}

// Nearest rotation in the Frobenius norm (SVD, with the sign fixed so that det = +1).
template <int D>
Eigen::Matrix<double, D, D> project_to_so(const Eigen::Matrix<double, D, D>& M) {
  Eigen::JacobiSVD<Eigen::Matrix<double, D, D>> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<double, D, D> S = Eigen::Matrix<double, D, D>::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) S(D - 1, D - 1) = -1.0;
  return svd.matrixU() * S * svd.matrixV().transpose();
}

template <int D>
std::vector<Eigen::Isometry3d> initialise(const PoseGraph& graph) {
  using MatD = Eigen::Matrix<double, D, D>;
  using Rhs = Eigen::Matrix<double, D, Eigen::Dynamic>;
  const std::size_t n = graph.nodes.size();
  const GraphComponents comp = connected_components(graph);
  std::vector<bool> fixed(n, false);
  for (std::size_t r : comp.root_of) fixed[r] = true;

  // 1. Rotations. With X_i = R_i^T, R_j = R_i R_ij reads X_j = R_ij^T X_i: every column of X
  //    (row of R) is an independent D-vector problem with the same matrix, so solve for all D
  //    columns at once as D right-hand sides.
  BlockSystem<D> rot(fixed, D);
  for (const PoseGraphEdge& e : graph.edges) {
    const MatD R_ij = rotation_block<D>(e.T_from_to);
    const Rhs Xi = rotation_block<D>(graph.nodes[e.from].T_world_node).transpose();
    const Rhs Xj = rotation_block<D>(graph.nodes[e.to].T_world_node).transpose();
    add_relative<D>(rot, static_cast<int>(e.from), static_cast<int>(e.to), R_ij.transpose(),
                    Rhs::Zero(D, D), se_sync_weights(e, graph.dimension).kappa, Xi, Xj);
  }
  const Eigen::MatrixXd X = rot.solve();
  std::vector<MatD> R(n);
  for (std::size_t i = 0; i < n; ++i) {
    R[i] = fixed[i] ? rotation_block<D>(graph.nodes[i].T_world_node)
                    : project_to_so<D>(X.middleRows<D>(rot.column[i]).transpose());
  }

  // 2. Translations: t_j - t_i = R_i t_ij, weighted by tau.
  BlockSystem<D> tra(fixed, 1);
  for (const PoseGraphEdge& e : graph.edges) {
    const Rhs c = R[e.from] * e.T_from_to.translation().head<D>();
    const Rhs ti = graph.nodes[e.from].T_world_node.translation().head<D>();
    const Rhs tj = graph.nodes[e.to].T_world_node.translation().head<D>();
    add_relative<D>(tra, static_cast<int>(e.from), static_cast<int>(e.to), MatD::Identity(), c,
                    se_sync_weights(e, graph.dimension).tau, ti, tj);
  }
  const Eigen::MatrixXd t = tra.solve();

  std::vector<Eigen::Isometry3d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = graph.nodes[i].T_world_node;
    if (fixed[i]) continue;
    out[i].linear().setIdentity();
    out[i].linear().template topLeftCorner<D, D>() = R[i];
    out[i].translation().template head<D>() = t.middleRows<D>(tra.column[i]);
  }
  return out;
}

}  // namespace

std::vector<Eigen::Isometry3d> chordal_initialization(const PoseGraph& graph) {
  if (const std::string err = validate(graph); !err.empty()) {
    throw std::invalid_argument("chordal_initialization: " + err);
  }
  return graph.dimension == 2 ? initialise<2>(graph) : initialise<3>(graph);
}

}  // namespace strata::estimation
