#pragma once
/// @file The mapping pipeline (DESIGN.md section 7): the one path a scan takes from the sensor
/// into a consistent map, used offline by `strata build-map` and online by the exploration loop.
///
/// Per scan: predict with odometry; MCL update; registration of the preprocessed scan against the
/// local map from the MCL estimate; acceptance (inlier ratio, fitness, degeneracy, size of the
/// correction); insertion at the accepted pose and the delta handed to every derived layer; a
/// pose-graph node with an odometry edge and, where accepted, a registration edge; loop-closure
/// search (scans near in space, far apart in sequence, registered scan to scan) and verification;
/// optimisation; a rebuild of the map from the stored scans when the optimised poses move. Scans
/// are kept in a scratch folder on disk, not in memory.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <memory>
#include <strata/estimation/mcl.hpp>
#include <strata/estimation/pipeline_params.hpp>
#include <strata/estimation/pose_graph.hpp>
#include <strata/estimation/registration_map_layer.hpp>
#include <strata/mapping/map_delta.hpp>
#include <strata/mapping/map_layer.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <string>
#include <utility>
#include <vector>

namespace strata::estimation {

/// One scan as it arrives.
struct ScanInput {
  std::vector<Eigen::Vector3f> points_sensor;  ///< Raw points in the sensor frame [m].
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();    ///< Odometry at the scan.
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();  ///< Sensor mounting.
  double stamp = 0.0;                                               ///< [s]
  std::string name;  ///< For reports (file name of a logged scan).
};

/// What became of a scan.
enum class ScanVerdict {
  first,         ///< The first scan: it defines the map frame.
  registered,    ///< Registration passed acceptance; inserted at its pose.
  rejected,      ///< Registration failed or was rejected; inserted at the MCL (or odometry) pose.
  unregistered,  ///< Registration is off: inserted at the MCL (or odometry) pose.
};

/// "first", "registered", "rejected", "unregistered".
const char* to_string(ScanVerdict verdict);

/// Wall time of each stage of one scan [s].
struct StageSeconds {
  double preprocess = 0, mcl = 0, registration = 0, insertion = 0, layers = 0, graph = 0,
         loop_closure = 0, optimization = 0, refinement = 0, rebuild = 0, total = 0;
  StageSeconds& operator+=(const StageSeconds& o);
  /// The stages by name, in pipeline order ("preprocess", "mcl", ..., "rebuild"; not total),
  /// for reports that list them.
  std::vector<std::pair<const char*, double>> named() const;
};

/// The pipeline's account of one scan.
struct ScanReport {
  std::size_t index = 0;  ///< Position in the sequence (the pose-graph node).
  std::string name;
  ScanVerdict verdict = ScanVerdict::first;
  std::string reason;  ///< Why registration was rejected; empty otherwise.
  Eigen::Isometry3d T_map_base = Eigen::Isometry3d::Identity();  ///< Where the scan went in.
  /// Of a left perturbation (rotation vector [rad], translation [m]) of T_map_base in the map
  /// frame: registration's where accepted, otherwise the prediction's.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double inlier_ratio = 0.0;  ///< Of the registration (0 when none ran).
  double fitness = 0.0;       ///< Mean squared correspondence distance [m^2].
  std::size_t points = 0;     ///< Points that went into the map.
  int loop_closures = 0;      ///< Loop-closure edges this scan added.
  bool optimized = false;     ///< The pose graph was optimised after this scan.
  bool rebuilt = false;       ///< The map was rebuilt from the stored scans.
  /// The whole change of the map this scan made (full when the map was rebuilt).
  mapping::MapDelta delta;
  StageSeconds seconds;
  /// With tilt_from_odometry, of a registered scan: the angle between the roll and pitch
  /// registration found and the odometry's, which the scan went in with [rad]; NaN otherwise.
  double tilt_disagreement = NAN;
  /// One line for the user, empty mostly: set on the first registered scan whose
  /// tilt_disagreement exceeds 3 degrees (the odometry's roll and pitch are likely not measured).
  std::string warning;
};

/// The pipeline's account of one localization between 3D scans (MappingPipeline::localize).
struct LocalizeReport {
  /// MCL's estimate was taken: T_map_odom() follows it until the next 3D scan.
  bool applied = false;
  std::string reason;  ///< Why not, when not applied.
  /// The pose MCL put the robot at where applied, otherwise odometry's prediction [map frame].
  Eigen::Isometry3d T_map_base = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< MCL's, of (x, y, yaw).
  std::size_t beams = 0;  ///< Beams that ended in mapped cells and weighed the particles.
  double seconds = 0.0;
};

/// Totals over the scans so far.
struct PipelineCounts {
  std::size_t scans = 0, points = 0, registered = 0, registration_failures = 0, loop_closures = 0,
              loop_candidates = 0, optimizations = 0, rebuilds = 0;
  /// localize() calls, and those whose estimate was taken.
  std::size_t localizations = 0, localizations_applied = 0;
  /// Joint refinement (MetascanParams::refinement_rounds): rounds run, registrations whose
  /// result was not taken.
  std::size_t refinement_rounds = 0, refinement_rejected = 0;
  /// With tilt_from_odometry: registered scans whose tilt was compared with the odometry's
  /// (ScanReport::tilt_disagreement), and those more than 3 degrees apart.
  std::size_t tilt_checks = 0, tilt_disagreements = 0;
  /// Registrations taken from a guess turned about the vertical after the gates rejected the
  /// first (AcceptanceParams::retry_heading_steps); counted in `registered` as well.
  std::size_t turned_registrations = 0;
  /// Registrations with a direction held at the guess for lack of support
  /// (RefineParams::min_direction_support); counted in `registered` as well.
  std::size_t held_registrations = 0;
  StageSeconds seconds;
};

/// The pipeline. Owns the map, its traversability layer, registration's wall lines and MCL;
/// layers of others (the planner, the explored/frontier state) are attached and updated in the
/// order attached, after its own, with every delta. While no layer is attached (offline, as in
/// build-map) and MCL's recovery is off (kidnap_ratio and local_ratio 0, the pipeline's
/// defaults), traversability and MCL's candidate patches, which nothing reads between scans
/// then, are brought up to date when read (traversability(), mcl(), finish()) instead of after
/// every scan; registration's wall lines always follow every delta. Not thread-safe.
class MappingPipeline {
 public:
  /// @throws std::invalid_argument when validate(params) reports a problem; std::runtime_error
  /// when the scratch folder cannot be made.
  explicit MappingPipeline(const MappingPipelineParams& params = {});
  ~MappingPipeline();
  MappingPipeline(const MappingPipeline&) = delete;
  MappingPipeline& operator=(const MappingPipeline&) = delete;

  /// Localizes `scan`, inserts it and updates every layer.
  /// @throws std::invalid_argument on a non-finite pose or a sensor position beyond
  /// insert.max_abs_coordinate or the map's range (the pipeline is left as it was);
  /// std::runtime_error when the scratch folder cannot be written.
  ScanReport add_scan(const ScanInput& scan);

  /// Localizes the robot between 3D scans from a scan that is not inserted (a single laser line
  /// taken while driving): MCL predicts with odometry since its last step and weighs the scan's
  /// beams against the map; where its estimate has converged and lies within what odometry can
  /// be off, T_map_odom() follows it until the next add_scan (whose prediction then starts
  /// there). Changes neither the map nor the pose graph. Needs MCL (params.use_mcl) and a first
  /// scan; otherwise returns a report with applied = false and the reason.
  /// @throws std::invalid_argument on a non-finite pose.
  LocalizeReport localize(const ScanInput& scan);

  /// The end of a log: optimises once more (when edges were added since the last optimisation),
  /// runs the joint refinement when MetascanParams::refinement_rounds asks for it, and rebuilds
  /// the map when poses moved. Returns the report of that step (index = scans). The refined
  /// poses are the graph's nodes; its edges stay those measured scan by scan.
  ScanReport finish();

  /// Registers a derived layer: it is brought to the current revision now (unless it reflects
  /// it already: a layer just built from this map) and updated after every change. It must
  /// outlive the pipeline or be detached first.
  void attach(mapping::MapLayer& layer);
  void detach(mapping::MapLayer& layer);

  const mapping::MlsMap& map() const { return map_; }
  /// At the map's current revision.
  const mapping::TraversabilityMap& traversability() const;
  const RegistrationMapLayer& registration_layer() const { return walls_; }
  /// The filter, once the first scan gave it a map; nullptr before that or with MCL off. Its
  /// candidates reflect the map's current revision.
  const MonteCarloLocalization* mcl() const;
  /// Nodes (one per scan, T_world_node = T_map_base) and edges so far.
  const PoseGraph& graph() const { return graph_; }
  /// The corrected T_map_base of every scan, in order.
  std::vector<Eigen::Isometry3d> trajectory() const;
  /// Maps odometry into the map frame, from the latest scan or the latest localization applied
  /// since: T_map_base = T_map_odom T_odom_base.
  Eigen::Isometry3d T_map_odom() const;
  PipelineCounts counts() const { return counts_; }
  const MappingPipelineParams& params() const { return params_; }
  /// The scratch folder holding the scans.
  const std::string& scratch_dir() const;

 private:
  struct Impl;
  MappingPipelineParams params_;
  mapping::MlsMap map_;
  mutable mapping::TraversabilityMap traversability_;  // see catch_up()
  RegistrationMapLayer walls_;
  std::unique_ptr<MonteCarloLocalization> mcl_;
  PoseGraph graph_;
  PipelineCounts counts_;
  std::vector<mapping::MapLayer*> attached_;
  std::unique_ptr<Impl> impl_;

  void update_layers(const mapping::MapDelta& delta);
  // The points whose end, from `T_map_sensor`, lies in a cell with patches.
  std::vector<Eigen::Vector3f> in_mapped_cells(const std::vector<Eigen::Vector3f>& points_sensor,
                                               const Eigen::Isometry3d& T_map_sensor) const;
  // Traversability and MCL's candidates may lag the map (see the class comment).
  bool lazy_layers() const;
  // Brings them to the map's revision: incrementally after one change, in full after several.
  void catch_up() const;
  mutable std::vector<mapping::MapDelta> pending_;
  // Optimisation when loops were added, the joint refinement when `final_pass`, then a rebuild
  // when poses moved.
  ScanReport settle(bool final_pass);
  friend struct Impl;
};

}  // namespace strata::estimation
