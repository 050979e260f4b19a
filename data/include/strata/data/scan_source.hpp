#pragma once
/// @file Logged scans behind one interface (DESIGN.md section 8): strata's scan log, 3DTK folders,
/// KITTI Velodyne folders and PCD folders with a TUM trajectory. A source is opened once (it
/// lists the scan files and reads the poses) and reads one scan at a time, so a log of thousands
/// of scans is never held in memory. Adding a format is one file in data/src that builds the
/// index and names a point reader.
///
/// Frames everywhere: right-handed, metres, x forward, y left, z up. "odom" is the frame of the
/// source's poses (odometry, an initial guess or a reference trajectory); where a format knows no
/// robot base, the base is the sensor (T_base_sensor = identity).

#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <strata/data/kitti_reader.hpp>
#include <strata/data/scan.hpp>
#include <strata/data/threedtk_reader.hpp>
#include <string>

namespace strata::data {

/// rosbag: a ROS 1 bag, opened by strata::ros (ros/include/strata/ros/bag_source.hpp); the data
/// module itself knows no ROS, so open_scan_source refuses it.
enum class SourceFormat { scan_log, threedtk, kitti, pcd_folder, rosbag };

/// "scan_log", "3dtk", "kitti", "pcd_folder", "rosbag".
const char* to_string(SourceFormat format);

/// What a source says about its sensor. Formats that state nothing use these defaults; options
/// override them.
struct SensorLimits {
  double min_range = 0.0;  ///< Closer points are junk returns [m].
  /// Points this far or farther are no-returns [m]; infinity: no limit.
  double max_range = std::numeric_limits<double>::infinity();
  std::optional<double> range_sigma;  ///< Range noise std-dev [m]; nullopt when not stated.
};

/// Empty when usable, else one line naming the first bad value.
std::string validate(const SensorLimits& limits);

/// One scan as the mapping pipeline needs it.
struct SourceScan {
  std::size_t index = 0;  ///< Position in the source, 0-based.
  std::string name;       ///< File name of the scan, for messages and reports.
  /// Points in the sensor frame [m]; scan.T_world_sensor = T_odom_base * T_base_sensor, the
  /// source's initial guess; scan.stamp [s].
  Scan scan;
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> T_world_base_true;  ///< Ground truth where the format has it.
};

struct SourceInfo {
  SourceFormat format = SourceFormat::scan_log;
  std::string dir;  ///< The folder that was opened.
  SensorLimits sensor;
  bool has_ground_truth = false;  ///< Every SourceScan carries T_world_base_true.
  /// Height of the base origin above the ground contact [m], where the source records one (a
  /// scan log of a ground robot); MCL needs it. nullopt for formats that know no robot base.
  std::optional<double> base_height;
};

/// A sequence of logged scans. read() is const and keeps no state, so threads may share a source.
class ScanSource {
 public:
  virtual ~ScanSource() = default;
  virtual std::size_t size() const = 0;
  virtual const SourceInfo& info() const = 0;
  /// File name of scan `i`, without reading it. @throws std::out_of_range.
  virtual std::string name(std::size_t i) const = 0;
  /// Reads scan `i` from disk.
  /// @throws ParseError whose one-line message names the file: a missing, unreadable or corrupt
  ///         scan (the caller may skip it and go on); std::out_of_range when i >= size().
  virtual SourceScan read(std::size_t i) const = 0;
  /// Laser lines logged between the scans to localize from, not to insert (strata's scan log
  /// where the run localized between its scans; every other format has none), in time order.
  virtual std::size_t line_count() const { return 0; }
  /// Reads line `k` (its points, stamp, odometry and mount; name "lines/NNNNNN.pcd").
  /// @throws ParseError naming a missing or corrupt file; std::out_of_range when k >= line_count().
  virtual SourceScan read_line(std::size_t k) const;
};

/// strata's scan log (scan_log.hpp): the poses are odometry.tum, ground truth ground_truth.tum
/// where present, the limits, T_base_sensor and base_height come from sensor.yaml (max_range 0
/// there means none).
/// @throws ParseError naming file (and line) on a malformed sensor.yaml or TUM file, pose counts
///         that differ from scan_count, or a log with no scans.
std::unique_ptr<ScanSource> open_scan_log(const std::string& dir);

struct ThreeDtkSourceOptions {
  ThreeDtkPoseSource poses = ThreeDtkPoseSource::initial_pose;  ///< .pose or slam6d's .frames.
  std::string frames_dir;  ///< Folder of the .frames files; empty: the scan folder.
  SensorLimits sensor{kThreeDtkMinRange, kThreeDtkMaxRange, std::nullopt};  ///< 3DTK's own limits.
};

/// A 3DTK folder: scanNNN.3d in ascending NNN, each posed by scanNNN.pose (or the last line of
/// scanNNN.frames), converted to strata's frame. The base is the sensor.
/// @throws ParseError naming the folder when it holds no scan, or the pose file that is missing or
///         malformed; std::invalid_argument on invalid options.
std::unique_ptr<ScanSource> open_3dtk_folder(const std::string& dir,
                                             const ThreeDtkSourceOptions& options = {});

struct KittiSourceOptions {
  std::string poses;  ///< Poses file (12 numbers a line, T_world_cam0); empty: found, see below.
  std::string calib;  ///< Calibration file with a `Tr:` line (T_cam0_velo); empty: found.
  KittiLayout layout = KittiLayout::automatic;
  SensorLimits sensor;
};

/// A KITTI odometry folder: `*.bin` scans in `velodyne/` or in the folder itself. Poses:
/// `poses.txt`, `NN.txt` or `poses_*.txt` in the folder (exactly one of them), else
/// `../../poses/<folder name>.txt` (the KITTI `sequences/NN` layout). Calib: `calib.txt` or
/// `calib_*.txt`. When every scan is named by a number (000123.bin), scans go in number order
/// and each takes its line of the poses file, so a subset of a sequence works; otherwise scans go
/// in name order and take the poses in order. The poses are the camera's,
/// so T_odom_velo = Tr^-1 * P_i * Tr: the Velodyne's pose in the frame of the Velodyne at frame 0.
/// They are KITTI's ground truth (GPS/INS) and so also fill T_world_base_true. The base is the
/// Velodyne. Stamps come from `times.txt` beside the calib when present, else 0.1 s per frame.
/// @throws ParseError naming the folder (no scans, no or several poses/calib candidates) or the
///         file and line (malformed line, no `Tr:`, too few poses); std::invalid_argument on
///         invalid options.
std::unique_ptr<ScanSource> open_kitti_folder(const std::string& dir,
                                              const KittiSourceOptions& options = {});

struct PcdFolderSourceOptions {
  /// When set, the trajectory holds T_world_base and the sensor sits at this fixed T_base_sensor;
  /// otherwise the trajectory holds T_world_sensor and the base is the sensor.
  std::optional<Eigen::Isometry3d> T_base_sensor;
  SensorLimits sensor;
};

/// Empty when usable, else one line naming the first bad value.
std::string validate(const PcdFolderSourceOptions& options);

/// A folder of `*.pcd` scans (points in the sensor frame), sorted by name, with the TUM file
/// `trajectory_tum` holding one pose per scan in the same order; stamps come from it. The PCD
/// VIEWPOINT is ignored (the trajectory is the pose) and NaN points are kept, as read_pcd does.
/// @throws ParseError naming the folder when it holds no PCD file, or the trajectory's file and
///         line when it is malformed or has fewer (or more) poses than there are scans;
///         std::invalid_argument on invalid options.
std::unique_ptr<ScanSource> open_pcd_folder(const std::string& dir,
                                            const std::string& trajectory_tum,
                                            const PcdFolderSourceOptions& options = {});

/// Everything `open_scan_source` needs; only the options of `format` are used.
struct ScanSourceOptions {
  SourceFormat format = SourceFormat::scan_log;
  std::string trajectory;  ///< TUM file: required for pcd_folder, refused for the others.
  ThreeDtkSourceOptions threedtk;
  KittiSourceOptions kitti;
  PcdFolderSourceOptions pcd;
};

/// Opens `dir` as `options.format` (what `strata build-map --log|--3dtk|--kitti|--pcd` calls).
/// @throws as the opener of that format; std::invalid_argument when a trajectory is missing for
///         pcd_folder or given for another format, or for rosbag (strata::ros opens bags).
std::unique_ptr<ScanSource> open_scan_source(const std::string& dir,
                                             const ScanSourceOptions& options);

}  // namespace strata::data
