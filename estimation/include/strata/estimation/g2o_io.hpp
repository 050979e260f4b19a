#pragma once
/// @file Reading and writing pose graphs in the g2o text format.

#include <strata/estimation/pose_graph.hpp>
#include <string>
#include <vector>

namespace strata::estimation {

/// Reads a .g2o file with the records VERTEX_SE3:QUAT, EDGE_SE3:QUAT (3D) or VERTEX_SE2,
/// EDGE_SE2 (2D); blank lines and lines starting with '#' are skipped.
///
/// `VERTEX_SE3:QUAT id x y z qx qy qz qw` is T_world_id; `EDGE_SE3:QUAT i j x y z qx qy qz qw`
/// is T_ij ~ T_i^-1 T_j followed by the 21 upper-triangular entries (row-major) of the 6x6
/// information. `VERTEX_SE2 id x y theta`; `EDGE_SE2 i j dx dy dtheta I11 I12 I13 I22 I23 I33`.
/// Quaternions within 1e-3 of unit length are normalised. Nodes are kept in increasing id order;
/// edges between consecutive ids become EdgeKind::odometry, the others EdgeKind::loop_closure.
/// A file without vertices gets its nodes from the edges' ids and its initial guess from a
/// spanning tree of its edges (see spanning_tree_guess()).
///
/// Graphs as published (each gives one warning "file:line: treatment" in `warnings`):
/// - an information matrix that is not positive definite as a whole but whose translation and
///   rotation blocks are: its block-diagonal part is used (the blocks are all the chordal model
///   uses, as SE-Sync does);
/// - a zero information matrix: the edge constrains nothing and is dropped;
/// - an edge without its information values: the identity, g2o's default;
/// - a self-loop: dropped;
/// - an edge repeated between the same vertices: both kept, as independent measurements;
/// - vertices without edges (they keep their poses) and several connected components (each
///   keeps its first vertex fixed): one warning each.
/// @throws strata::data::ParseError, one line naming file and line, on an unknown record, a
/// wrong number of values, a non-finite value, a non-unit quaternion, a duplicate vertex, an
/// information matrix whose blocks are not positive definite either, 2D and 3D records mixed,
/// or an edge to a vertex the file does not have; std::runtime_error if the file cannot be read.
PoseGraph read_g2o(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// Writes the graph atomically in the same format, with full double precision so that reading
/// the file back reproduces every pose and information entry to rounding (about 1e-15).
/// @throws std::invalid_argument if validate(graph) fails; std::runtime_error on write errors.
void write_g2o(const std::string& path, const PoseGraph& graph);

}  // namespace strata::estimation
