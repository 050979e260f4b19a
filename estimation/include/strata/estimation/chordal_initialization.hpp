#pragma once
/// @file Chordal initialization: rotations from a linear relaxation, then the best translations.

#include <strata/estimation/pose_graph.hpp>
#include <vector>

namespace strata::estimation {

/// An initial guess that needs no initial guess (Martinec and Pajdla, CVPR 2007; Carlone et
/// al., "Initialization techniques for 3D SLAM", ICRA 2015, sec. IV-B):
/// 1. rotations: minimise sum kappa_ij ||R_j - R_i R_ij||_F^2 over unconstrained d x d matrices
///    (a sparse linear least-squares problem whose d rows decouple), then project each onto SO(d)
///    with an SVD;
/// 2. translations: with those rotations fixed, minimise sum tau_ij ||t_j - t_i - R_i t_ij||^2,
///    again linear (a weighted graph Laplacian).
/// kappa and tau are the SE-Sync weights (se_sync_weights()), so step 2 is exact for the SE-Sync
/// objective F. The first node of every connected component keeps its pose (the gauge).
/// @return one pose per node, in node order.
/// @throws std::invalid_argument if validate(graph) fails; std::runtime_error if a sparse
/// factorisation fails (it cannot for a valid graph).
std::vector<Eigen::Isometry3d> chordal_initialization(const PoseGraph& graph);

}  // namespace strata::estimation
