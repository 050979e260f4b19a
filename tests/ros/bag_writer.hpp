#pragma once
// Test bags written with rosbag::Bag (no master needed): a scan log as PointCloud2 + odometry +
// tf, and the lines of a tilting laser as LaserScan + tf; and the comparison of the maps built.

#include <Eigen/Geometry>
#include <cstdint>
#include <strata/data/scan_log.hpp>
#include <string>
#include <vector>

namespace strata::test {

struct CloudBagOptions {
  bool odometry = true;    ///< nav_msgs/Odometry on /odom (child base_link).
  bool odom_tf = true;     ///< odom -> base_link on /tf at each scan.
  bool sensor_tf = true;   ///< base_link -> scan_sensor (static, or on /tf when it varies).
  bool padded = true;      ///< point_step 16 (x, y, z, 4 bytes of padding) and a NaN point a scan.
  bool organised = false;  ///< Two rows (the second may be shorter: row_step padding).
  std::string cloud_topic = "/cloud";
  std::size_t posed_scans = SIZE_MAX;  ///< Odometry and odom tf for the first this many scans.
};

/// Writes `log` into `bag_file`: scan i as a PointCloud2 in frame scan_sensor at its stamp;
/// base_link -> base_footprint (static, z = -base_height) when the log records one.
void write_cloud_bag(const data::ScanLog& log, const std::string& bag_file,
                     const CloudBagOptions& options = {});

/// One laser line for write_lines_bag.
struct TestLine {
  double stamp = 0.0;
  Eigen::Isometry3d T_base_laser = Eigen::Isometry3d::Identity();
  std::vector<float> ranges;
};

struct LinesBagOptions {
  double angle_min = -M_PI / 2, angle_increment = M_PI / 180;
  double range_min = 0.1, range_max = 30.0;
};

/// Lines on /scan in frame laser; base_link -> laser on /tf at each line's stamp; odom ->
/// base_link on /tf at `odom_stamps`; base_link -> scan_sensor static at T_base_sensor.
void write_lines_bag(const std::string& bag_file, const std::vector<TestLine>& lines,
                     const std::vector<std::pair<double, Eigen::Isometry3d>>& odom,
                     const Eigen::Isometry3d& T_base_sensor, const LinesBagOptions& options = {});

/// Cells of map file `a` whose patches differ from `b`'s in number or by more than `tolerance` in
/// height, plus cells only one of them has.
std::size_t differing_patches(const std::string& a, const std::string& b, float tolerance);

/// Largest distance between the positions of two trajectories of the same length [m]; infinity
/// when the lengths differ.
double largest_position_difference(const std::vector<Eigen::Isometry3d>& a,
                                   const std::vector<Eigen::Isometry3d>& b);

}  // namespace strata::test
