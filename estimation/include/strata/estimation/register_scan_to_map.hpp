#pragma once
/// @file Scan-to-MLS-map registration (DESIGN.md section 7): PCL ICP/GICP against the map's patch
/// surfaces, then a Ceres refinement with robust height residuals against horizontal patches
/// and horizontal point-to-plane residuals against vertical ones (walls).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <strata/estimation/registration_map_layer.hpp>
#include <strata/estimation/registration_params.hpp>
#include <strata/estimation/registration_result.hpp>
#include <strata/mapping/mls_map.hpp>
#include <vector>

namespace strata::estimation {

/// Registers the scan `source` (sensor frame, preprocessed: finite, in range, downsampled) to
/// `map`. A source point is measured against the horizontal patch of its cell closest in height
/// and against the walls (vertical patches whose span contains its height, within
/// params.refine.wall_search_cells cells); the closer of the two counts. A wall's normal comes
/// from a line fitted to the cell centres of the vertical patches around it, so walls are known
/// to the map's resolution only.
/// @param T_map_source_init Initial guess, mapping source points into the map frame.
/// @return result.T_target_source is T_map_source; failed (never throws) for an empty scan or
///         map, too few correspondences, degenerate geometry (only a floor) or no convergence.
/// @throws std::invalid_argument when validate(params) reports a problem.
RegistrationResult register_scan_to_map(const std::vector<Eigen::Vector3f>& source,
                                        const mapping::MlsMap& map,
                                        const Eigen::Isometry3d& T_map_source_init,
                                        const RegistrationParams& params = {});

/// The same against a registration layer kept current from the map's deltas (the mapping
/// pipeline's way: nothing is recomputed per call). The coarse stage takes the map's surfaces
/// within params.coarse.map_radius of the initial sensor position.
/// @throws std::invalid_argument as above, or when the layer's wall_search_cells differs from
/// params.refine.wall_search_cells.
RegistrationResult register_scan_to_map(const std::vector<Eigen::Vector3f>& source,
                                        const mapping::MlsMap& map,
                                        const RegistrationMapLayer& surfaces,
                                        const Eigen::Isometry3d& T_map_source_init,
                                        const RegistrationParams& params = {});

}  // namespace strata::estimation
