#pragma once
/// @file KITTI odometry text files: the ground-truth poses (`poses/NN.txt`), the calibration
/// (`calib.txt`) and the frame times (`times.txt`), and the Velodyne poses that follow from them.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace strata::data {

/// Reads a KITTI poses file: one pose a line, 12 numbers, the top three rows of T_world_cam0
/// (row-major; world = the left camera at frame 0; metres). The files print 7 digits, so each
/// rotation is projected onto the nearest rotation matrix.
/// @throws ParseError naming file and line: not 12 numbers, or a matrix that is not a rotation
///         (off by more than 1e-3).
std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path);

/// Reads T_cam0_velo (p_cam = Tr * p_velo) from the `Tr:` line of a KITTI calib.txt
/// (`Tr_velo_to_cam:` as in the raw and object data sets is accepted too). Other lines are ignored.
/// @throws ParseError naming file and line on a malformed Tr line, or the file when it has none.
Eigen::Isometry3d read_kitti_velo_to_cam(const std::string& path);

/// Reads a KITTI times.txt: one stamp [s] a line. @throws ParseError naming file and line.
std::vector<double> read_kitti_times(const std::string& path);

/// The Velodyne's pose in the frame of the Velodyne at frame 0, from the camera's KITTI pose:
/// T_velo0_velo = Tr^-1 * T_cam0_cam * Tr, with Tr = T_cam_velo (the same rigid mount at all
/// times).
Eigen::Isometry3d kitti_velodyne_pose(const Eigen::Isometry3d& T_world_cam,
                                      const Eigen::Isometry3d& T_cam_velo);

}  // namespace strata::data
