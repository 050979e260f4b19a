#pragma once
/// @file Parameters of scan registration (scan to scan and scan to MLS map): a coarse PCL
/// alignment followed by a Ceres refinement with robust point-to-plane residuals.

#include <string>

namespace strata::estimation {

/// The PCL algorithm of the coarse stage.
enum class CoarseMethod {
  none,  ///< Start the refinement from the initial guess directly.
  icp,   ///< pcl::IterativeClosestPoint (point to point).
  gicp,  ///< pcl::GeneralizedIterativeClosestPoint (plane to plane).
};

struct CoarseParams {
  CoarseMethod method = CoarseMethod::icp;
  double voxel_size = 1.5;                   ///< Both clouds are downsampled to this first [m].
  double max_correspondence_distance = 3.0;  ///< Pairs farther apart are ignored [m].
  int max_iterations = 15;                   ///< PCL iterations (the refinement finishes).
  double transformation_epsilon = 1e-5;      ///< PCL stops when the update is below this.
  /// Scan to map: the coarse stage aligns to the map's surfaces within this distance of the
  /// initial sensor position (the local map) [m].
  double map_radius = 40.0;
};

/// The robust loss on each residual (metres).
enum class ResidualLoss { huber, cauchy };

/// What a source point is measured against in scan-to-scan registration.
enum class ScanMetric {
  point_to_plane,  ///< The local plane at the nearest target point (Chen and Medioni).
  point_to_point,  ///< The nearest target point itself, one residual per axis (Besl and McKay).
};

struct RefineParams {
  ScanMetric metric = ScanMetric::point_to_plane;  ///< Scan to scan only.
  double max_correspondence_distance = 1.0;        ///< Pairs farther apart are ignored [m].
  int max_iterations = 100;   ///< Rounds of re-association followed by a Ceres solve.
  int solver_iterations = 2;  ///< Ceres (Levenberg-Marquardt) iterations per round.
  /// Rounds run first on an evenly strided subset of about this many source points, then on all
  /// of them; 0 uses all points throughout.
  int subsample_points = 2000;
  ResidualLoss loss = ResidualLoss::huber;
  double loss_scale = 0.1;              ///< Residuals beyond this are down-weighted [m].
  double translation_tolerance = 5e-4;  ///< Converged when a round moves less than this [m]
  double rotation_tolerance = 5e-5;     ///< and turns less than this [rad].
  int plane_neighbours = 10;            ///< Target points fitting each local plane (scan to scan).
  double max_plane_variation = 0.1;     ///< lambda_min / sum(lambda) above this: not a plane.
  int wall_search_cells = 2;  ///< Vertical patches are sought this many cells around a point.
  /// Scan to map: a point farther than this from a wall line is not measured against it [m].
  /// A wall is known to half a cell; a point 0.15 m or more off is mostly the unmapped far face
  /// of a thin wall (seen for the first time through a door), which would pull the scan onto the
  /// near face.
  double max_wall_distance = 0.12;
  /// Scan to map: once the rounds have converged, more rounds follow in which a point farther
  /// than this above or below its cell's horizontal surface is not measured against it [m]:
  /// near the optimum such a point lies on something else (a wall beside the floor; pieces of
  /// a far wall seen at a grazing angle through a door, kept as horizontal patches at random
  /// heights), and its constant robust pull tilted scans by a degree. The verdict (fitness,
  /// inliers) still counts every point within max_correspondence_distance. 0: no such rounds.
  double max_height_distance = 0.3;
  double inlier_distance =
      0.2;  ///< A source point closer than this to the target is an inlier [m].
  int min_correspondences = 30;    ///< Fewer: failed.
  double min_inlier_ratio = 0.05;  ///< Lower: failed (no overlap or a wrong basin).
  /// Smallest / largest eigenvalue of the scaled 6x6 Gauss-Newton Hessian below this: the
  /// geometry does not constrain all six degrees of freedom (a plane, a corridor): failed.
  double degeneracy_threshold = 1e-4;
  /// Every direction of the pose needs at least this much support: an eigenvalue of the scaled,
  /// robustly weighted Gauss-Newton Hessian (rotations about the points' centroid scaled to
  /// metres; a point whose plane's normal lies along the direction gives up to 1). A weaker
  /// direction, such as the length of a corridor two walls and a floor leave to a few points
  /// of a far corner, is held at the initial guess: the refinement is run again from the
  /// guess with its steps projected off those directions (solution remapping, Zhang, Kaess and
  /// Singh, ICRA 2016), and the covariance says the registration does not know them (1 m).
  /// Along the campus world's bare western edge, directions of 7-22 points let scan after scan
  /// slide 0.1-0.3 m along it while the covariance claimed 1 cm. 0: nothing is held.
  double min_direction_support = 30.0;
};

struct RegistrationParams {
  CoarseParams coarse;
  RefineParams refine;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const RegistrationParams& params);

}  // namespace strata::estimation
