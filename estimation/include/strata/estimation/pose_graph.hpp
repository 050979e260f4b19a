#pragma once
/// @file The pose graph: nodes (scan poses) and relative-pose measurements between them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

namespace strata::estimation {

/// Where an edge's measurement comes from. g2o files carry no type: their edges between
/// consecutive ids are read as odometry, all others as loop closures.
enum class EdgeKind { odometry, registration, loop_closure };

/// "odometry", "registration", "loop_closure".
const char* to_string(EdgeKind kind);

/// One pose of the graph.
struct PoseGraphNode {
  int id = 0;  ///< The id in files (g2o vertex id).
  Eigen::Isometry3d T_world_node = Eigen::Isometry3d::Identity();  ///< Estimate of the pose.
};

/// A measurement T_from_to ~ T_world_from^-1 * T_world_to with its information matrix.
struct PoseGraphEdge {
  std::size_t from = 0;  ///< Index into PoseGraph::nodes (not the id).
  std::size_t to = 0;    ///< Index into PoseGraph::nodes (not the id).
  EdgeKind kind = EdgeKind::odometry;
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();  ///< Measured relative pose.
  /// Information (inverse covariance) in g2o's order. 3D: (x, y, z, qx, qy, qz), the rotational
  /// part belonging to the quaternion's vector part (about half the rotation vector). 2D: the
  /// upper-left 3x3 block in the order (x, y, theta); the rest is zero.
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Identity();
};

/// Nodes and edges. A value type. 2D graphs keep their poses as 3D isometries in the z = 0
/// plane, rotated about z only.
struct PoseGraph {
  int dimension = 3;  ///< 2 (SE(2)) or 3 (SE(3)).
  std::vector<PoseGraphNode> nodes;
  std::vector<PoseGraphEdge> edges;
};

/// Empty when the graph is usable, otherwise a one-line description of the first problem:
/// dimension not 2 or 3, an edge index out of range or a self-loop, non-finite values, an
/// information matrix (its 3x3 block in 2D) that is not symmetric positive definite.
std::string validate(const PoseGraph& graph);

/// Tangent dimension of one pose: 3 in 2D, 6 in 3D.
inline int pose_dof(const PoseGraph& graph) { return graph.dimension == 2 ? 3 : 6; }

/// The heading of a pose about z [rad], as 2D graphs use it.
double yaw_of(const Eigen::Isometry3d& T);

/// The planar pose (x [m], y [m], theta [rad]) as a 3D isometry.
Eigen::Isometry3d planar_pose(double x, double y, double theta);

}  // namespace strata::estimation
