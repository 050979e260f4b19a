#pragma once
/// @file Reader for the 3DTK ("uos") scan format: scanNNN.3d with scanNNN.pose or scanNNN.frames.
///
/// 3DTK is left-handed (x right, y up, z forward) and in centimetres; everything returned here is
/// converted to strata's frame (right-handed: x forward, y left, z up) and to metres.

#include <Eigen/Geometry>
#include <strata/data/scan.hpp>
#include <string>
#include <vector>

namespace strata::data {

/// The range limits 3DTK's own dat/config.ini uses for its example scans [m]. Closer points are
/// junk returns near the sensor; points at about 32.76 m are no-return readings.
inline constexpr double kThreeDtkMinRange = 0.48;
inline constexpr double kThreeDtkMaxRange = 32.76;

/// Which pose to attach to a scan.
enum class ThreeDtkPoseSource {
  initial_pose,  ///< scanNNN.pose: tx ty tz [cm], rx ry rz [deg], R = Rx Ry Rz.
  last_frame,    ///< Last line of scanNNN.frames: 4x4 column-major matrix, translation in cm.
};

/// Converts a 3DTK rigid transform (3DTK frame, cm) into strata's frame in metres.
Eigen::Isometry3d from_3dtk_transform(const Eigen::Matrix4d& T_3dtk_cm);

/// Converts one 3DTK point (cm, left-handed) into strata's frame (m).
Eigen::Vector3d from_3dtk_point(const Eigen::Vector3d& p_3dtk_cm);

/// Reads a .pose file. @throws ParseError naming file and line.
Eigen::Isometry3d read_3dtk_pose(const std::string& path);

/// Reads the last line of a .frames file. @throws ParseError naming file and line.
Eigen::Isometry3d read_3dtk_last_frame(const std::string& path);

/// Reads scanNNN.3d (3 numbers a line, or 4 with reflectance, which is ignored).
/// @throws ParseError naming file and line.
std::vector<Eigen::Vector3f> read_3dtk_points(const std::string& path);

/// File name of scan `index` with extension `ext`: threedtk_file_name(7, "pose") is "scan007.pose".
std::string threedtk_file_name(int index, const std::string& ext);

/// Indices NNN of the files scanNNN.3d in `dir`, ascending.
/// @throws std::runtime_error when `dir` is not a readable folder.
std::vector<int> list_3dtk_scans(const std::string& dir);

/// Reads scan `index` of `dir` with its pose. `frames_dir` holds the .frames files (default:
/// `dir`).
Scan read_3dtk_scan(const std::string& dir, int index,
                    ThreeDtkPoseSource source = ThreeDtkPoseSource::initial_pose,
                    const std::string& frames_dir = "");

}  // namespace strata::data
