#include <Eigen/SVD>
#include <optional>
#include <strata/data/atomic_file.hpp>
#include <strata/data/kitti_poses.hpp>
#include <strata/data/parse_error.hpp>

#include "text_lines.hpp"

namespace strata::data {
namespace {

// 12 numbers, row-major 3 x 4, with the rotation projected onto SO(3).
Eigen::Isometry3d from_rows(const std::vector<double>& v, const std::string& path,
                            std::size_t line_no) {
  if (v.size() != 12) {
    throw ParseError::at_line(
        path, line_no,
        "expected 12 numbers (3 x 4 matrix, row-major), got " + std::to_string(v.size()));
  }
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = v[static_cast<std::size_t>(4 * r + c)];
    t(r) = v[static_cast<std::size_t>(4 * r + 3)];
  }
  if (!(R * R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-3) || R.determinant() < 0) {
    throw ParseError::at_line(path, line_no, "the 3 x 3 part is not a rotation");
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  T.translation() = t;
  return T;
}

}  // namespace

std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path) {
  const std::string text = read_file(path);
  std::vector<Eigen::Isometry3d> poses;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (detail::is_blank_or_comment(line)) return;
    poses.push_back(from_rows(detail::parse_numbers(line, path, line_no), path, line_no));
  });
  return poses;
}

Eigen::Isometry3d read_kitti_velo_to_cam(const std::string& path) {
  const std::string text = read_file(path);
  std::optional<Eigen::Isometry3d> Tr;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return;
    const std::string_view key = line.substr(0, colon);
    if (key != "Tr" && key != "Tr_velo_to_cam") return;
    if (Tr) throw ParseError::at_line(path, line_no, "a second " + std::string(key) + " line");
    Tr = from_rows(detail::parse_numbers(line.substr(colon + 1), path, line_no), path, line_no);
  });
  if (!Tr) throw ParseError::in_file(path, "no 'Tr:' line (the Velodyne-to-camera transform)");
  return *Tr;
}

std::vector<double> read_kitti_times(const std::string& path) {
  const std::string text = read_file(path);
  std::vector<double> times;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (detail::is_blank_or_comment(line)) return;
    const std::vector<double> v = detail::parse_numbers(line, path, line_no);
    if (v.size() != 1) throw ParseError::at_line(path, line_no, "expected one time [s]");
    times.push_back(v[0]);
  });
  return times;
}

Eigen::Isometry3d kitti_velodyne_pose(const Eigen::Isometry3d& T_world_cam,
                                      const Eigen::Isometry3d& T_cam_velo) {
  return T_cam_velo.inverse() * T_world_cam * T_cam_velo;
}

}  // namespace strata::data
