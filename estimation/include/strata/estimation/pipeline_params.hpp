#pragma once
/// @file Parameters of the mapping pipeline (DESIGN.md section 7): one struct nesting those of
/// every stage, each default living once, in its own struct.

#include <cmath>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/registration_params.hpp>
#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/mls_params.hpp>
#include <strata/mapping/traversability.hpp>
#include <string>

namespace strata::estimation {

/// When a scan-to-map registration is used. In exploration a scan sees much that the map does
/// not hold yet, so inlier ratio and fitness of correct registrations vary widely (on the
/// simulated indoor and campus logs of tests/estimation/mapping_pipeline_test.cpp: inlier ratios
/// 0.25 to 0.9, fitness up to 0.10 m^2); the limits below only catch registrations that found
/// almost nothing to match. A wrong basin shows as a correction larger than the odometry can be
/// off, which grows with the distance driven since the last accepted registration.
struct AcceptanceParams {
  double min_inlier_ratio = 0.15;  ///< Share of scan points within inlier_distance of the map.
  double max_fitness = 0.15;       ///< Mean squared correspondence distance [m^2].
  double max_translation = 0.3;    ///< Largest correction of the prediction [m], plus
  double max_translation_per_metre = 0.1;    ///< this per metre driven since the last accepted one;
  double max_rotation = 5.0 * M_PI / 180.0;  ///< [rad], plus
  double max_rotation_per_metre = 2.0 * M_PI / 180.0;  ///< [rad/m].
  /// After a localization since the last scan (MappingPipeline::localize) the prediction is
  /// that close: registration may correct it by this much [m], plus max_translation_per_metre
  /// per metre driven since (0: the gate above alone). A registration of little overlap can
  /// slide along a corridor; indoor.sdf showed 0.15 m, which then stayed in the map.
  double max_translation_after_localization = 0.1;
  /// A localization between scans (MappingPipeline::localize) is applied only when at least
  /// this many of its laser line's beams end in mapped cells. With fewer the particles' weights
  /// hardly differ and the estimate moves by chance: heading from the campus's north site into
  /// unmapped ground, lines with 19 and 14 such beams turned the estimate 5 and 10 degrees off
  /// and the robot, lost by 1.5 m, drove off the ramp's side. Indoor lines have 35 to 150 (the
  /// main job's), and none of indoor seeds 1-12 runs any differently for the rule.
  int min_localization_beams = 30;
  /// A registration these gates reject is tried again from its guess turned about the vertical
  /// by +-1, +-2, ... up to +-retry_heading_steps times retry_heading_step [rad]; of the
  /// registrations the gates pass, the one of lowest fitness is taken (0 steps: no retries).
  /// Odometry's heading can drift past registration's basin where no laser line localizes, as
  /// on entering a room: indoor.sdf with persistent drift (seed 9) had it 3.1 degrees off after
  /// 2.7 m; the scan registered 2.7 degrees off, the gates rejected that, and the scan went into
  /// the map at the prediction (APE 0.32 m at the end). From 2 degrees closer it registers
  /// within 0.3 degrees.
  double retry_heading_step = 2.0 * M_PI / 180.0;
  int retry_heading_steps = 2;
};

/// Loop closures: scans near in space, far apart in the sequence, registered scan to scan.
struct LoopClosureParams {
  bool enabled = true;
  double search_radius = 4.0;  ///< Candidates this close to the new scan, by the estimates [m].
  int min_separation = 10;     ///< Candidates at least this many scans earlier.
  int max_candidates = 1;      ///< Registrations tried per scan (the nearest first).
  /// A pair is tried again only after this many scans (it failed, or it is already closed).
  int retry_after = 20;
  double voxel_size = 0.2;  ///< Both scans are downsampled to this first [m].
  /// Verification of the scan-to-scan registration. Correct loop closures between scans up to
  /// 4 m apart in the simulated logs: inlier ratios 0.70 to 0.93, fitness 0.015 to 0.05 m^2
  /// (0.2 m voxels).
  double min_inlier_ratio = 0.6;
  double max_fitness = 0.06;     ///< [m^2]
  double max_translation = 2.0;  ///< Largest correction of the estimated relative pose [m].
  double max_rotation = 20.0 * M_PI / 180.0;  ///< [rad]
};

/// Uncertainty given to odometry edges: standard deviations growing with the motion.
struct OdometryEdgeNoise {
  double translation_per_metre = 0.05;  ///< [m/m]
  double translation_floor = 0.01;      ///< [m]
  double yaw_per_metre = 0.03;          ///< [rad/m]
  double yaw_per_radian = 0.05;         ///< [rad/rad]
  double rotation_floor = 0.005;        ///< [rad]
  double vertical = 0.02;               ///< z, measured (an IMU, the wheels) [m]
  double tilt = 0.01;                   ///< roll and pitch, measured [rad]
};

/// What a new scan is registered against.
enum class RegistrationTarget {
  /// The local MLS map: heights of its horizontal patches and its wall lines, kept current from
  /// the map's deltas. Fast, and accurate where the scene is walls and floors (the simulated
  /// logs: 3 cm); starts from the MCL or odometry estimate.
  map,
  /// The points of the latest scans at their estimates, scan to scan (slam6d's "metascan"):
  /// for sources whose pose guesses are rough and whose scenes the patches describe too coarsely
  /// (on the 3DTK scans, scan-to-map registration lands 5 to 7 cm and 1.3 degrees from the
  /// slam6d reference, scan to scans within 2 cm).
  scans,
};

/// "map" or "scans".
const char* to_string(RegistrationTarget target);

/// Registration against scans (RegistrationTarget::scans) and the joint refinement of finish().
struct MetascanParams {
  int scans = 3;  ///< The latest this many scans form the target.
  /// Source and target points are downsampled to this first [m]. The registration's result
  /// depends on it where the point density is very uneven (a tilting laser): on the 3DTK scans
  /// 0.03 m gives 1.5 to 2.6 cm, 0.08 m 2.6 to 5.7 cm against the reference.
  double voxel_size = 0.03;
  /// finish(): rounds that re-register every scan but the first against the points of all
  /// others within refinement_radius, at their current estimates (each pose updated at once),
  /// before the map is rebuilt. Joint registration of all scans, for short logs without
  /// odometry: it keeps every scan's downsampled points in memory while it runs. 0: off.
  int refinement_rounds = 0;
  double refinement_radius = 10.0;  ///< [m]
};

/// The pipeline's MCL defaults: kidnap detection and local reinjection off, since a growing map
/// explains new territory poorly at first (which looks like a kidnapping); 250 beams, since
/// registration refines the estimate; candidates refreshed within traversability's reach (2
/// cells) of a change.
MclParams pipeline_mcl_defaults();

/// The pipeline's registration defaults: no coarse stage (the MCL or odometry guess is within the
/// refinement's basin, and a coarse ICP on 1.5 m voxels slides along corridors), and convergence
/// at 2 mm / 0.2 mrad per round, since associating with cells jitters at that scale.
RegistrationParams pipeline_registration_defaults();

/// The pipeline's pose-graph defaults: the mahalanobis model from the current estimates (no
/// chordal initialization: they are close), a Huber loss on loop closures.
PoseGraphSolveParams pipeline_graph_defaults();

struct MappingPipelineParams {
  mapping::MlsParams map;
  mapping::InsertParams insert;  ///< Range limits and sensor noise of insertion.
  mapping::TraversabilityParams traversability;
  /// Of the scans before registration (and MCL): range limits and voxel size.
  PreprocessParams preprocess{0.0, 1e9, 0.15, false};
  RegistrationParams registration = pipeline_registration_defaults();
  bool register_scans = true;  ///< Off: every scan goes in at its MCL (or odometry) pose.
  /// The odometry's roll and pitch are measured against gravity (an IMU; the simulator's and
  /// the exploration loop's robots are): every scan goes in with them, and registration keeps
  /// only its position and heading. Without it the map can tilt a little with each registered
  /// scan and the next ones follow that floor (indoors the map sank 0.1 m over 15 m). Off for
  /// logs whose odometry is planar or whose tilt is not measured.
  bool tilt_from_odometry = false;
  RegistrationTarget registration_target = RegistrationTarget::map;
  MetascanParams metascan;  ///< Of RegistrationTarget::scans and the refinement in finish().
  /// MCL between odometry and registration. Needs a ground robot standing on the mapped
  /// terrain (a real T_base_sensor); sources that give sensor poses only turn it off.
  bool use_mcl = true;
  MclParams mcl = pipeline_mcl_defaults();
  /// Height of the base frame's origin above the ground contact [m] (a Pioneer 2-AT's is
  /// 0.11): MCL stands its particles on the mapped terrain.
  double base_height = 0.0;
  AcceptanceParams acceptance;
  LoopClosureParams loops;
  OdometryEdgeNoise odometry_noise;
  /// Floors added to registration covariances in the pose graph (point counts make them
  /// overconfident) [m], [rad].
  double registration_sigma_translation = 0.01, registration_sigma_rotation = 0.002;
  PoseGraphSolveParams graph = pipeline_graph_defaults();
  /// The map is rebuilt from the stored scans when an optimisation moves a pose by more than
  /// this [m] or [rad].
  double rebuild_translation = 0.02;
  double rebuild_rotation = 0.3 * M_PI / 180.0;
  /// Where scans are kept; empty: a fresh folder under the system's temporary directory,
  /// removed with the pipeline. A given folder is kept.
  std::string scratch_dir;
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const MappingPipelineParams& params);

}  // namespace strata::estimation
