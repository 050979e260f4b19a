#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/threedtk_reader.hpp>

#include "text_lines.hpp"

namespace strata::data {
namespace {

// Maps 3DTK axes onto ours: x_ours = z_3dtk, y_ours = -x_3dtk, z_ours = y_3dtk. Its determinant is
// -1, which is what turns the left-handed frame into a right-handed one.
Eigen::Matrix3d axes_from_3dtk() {
  Eigen::Matrix3d m;
  m << 0, 0, 1,  //
      -1, 0, 0,  //
      0, 1, 0;
  return m;
}

constexpr double kCentimetre = 0.01;

}  // namespace

Eigen::Isometry3d from_3dtk_transform(const Eigen::Matrix4d& T_3dtk_cm) {
  const Eigen::Matrix3d m = axes_from_3dtk();
  // p'_w = M p_w = (M R M^T)(M p) + M t: conjugating by M keeps a proper rotation.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m * T_3dtk_cm.topLeftCorner<3, 3>() * m.transpose();
  T.translation() = m * T_3dtk_cm.topRightCorner<3, 1>() * kCentimetre;
  return T;
}

Eigen::Vector3d from_3dtk_point(const Eigen::Vector3d& p_3dtk_cm) {
  return axes_from_3dtk() * p_3dtk_cm * kCentimetre;
}

Eigen::Isometry3d read_3dtk_pose(const std::string& path) {
  const std::string text = read_file(path);
  std::vector<std::vector<double>> rows;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (detail::is_blank_or_comment(line)) return;
    std::vector<double> v = detail::parse_numbers(line, path, line_no);
    if (v.size() != 3) throw ParseError::at_line(path, line_no, "expected 3 numbers");
    if (rows.size() == 2) throw ParseError::at_line(path, line_no, "more than 2 lines");
    rows.push_back(std::move(v));
  });
  if (rows.size() != 2) {
    throw ParseError::in_file(path, "expected 2 lines (tx ty tz, rx ry rz)");
  }
  const double deg = M_PI / 180.0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(rows[1][0] * deg, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(rows[1][1] * deg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rows[1][2] * deg, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = Eigen::Vector3d(rows[0][0], rows[0][1], rows[0][2]);
  return from_3dtk_transform(T);
}

Eigen::Isometry3d read_3dtk_last_frame(const std::string& path) {
  const std::string text = read_file(path);
  std::vector<double> last;
  std::size_t last_line = 0;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (detail::is_blank_or_comment(line)) return;
    std::vector<double> v = detail::parse_numbers(line, path, line_no);
    if (v.size() != 17) {
      throw ParseError::at_line(path, line_no, "expected 16 matrix entries and a tag");
    }
    last = std::move(v);
    last_line = line_no;
  });
  if (last.empty()) throw ParseError::in_file(path, "no frames");
  Eigen::Matrix4d T;
  for (int i = 0; i < 16; ++i) T(i % 4, i / 4) = last[static_cast<std::size_t>(i)];  // column-major
  // An Isometry3d must hold a rotation: its inverse() is the transpose (frames are written with
  // six digits, so 1e-3 is ample).
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  if (!(R * R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-3) || !(R.determinant() > 0)) {
    throw ParseError::at_line(path, last_line, "the 3 x 3 part of the frame is not a rotation");
  }
  return from_3dtk_transform(T);
}

std::vector<Eigen::Vector3f> read_3dtk_points(const std::string& path) {
  const std::string text = read_file(path);
  std::vector<Eigen::Vector3f> points;
  points.reserve(text.size() / 24);
  const Eigen::Matrix3d m = axes_from_3dtk() * kCentimetre;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (detail::is_blank_or_comment(line)) return;
    const std::vector<double> v = detail::parse_numbers(line, path, line_no);
    if (v.size() != 3 && v.size() != 4) {
      throw ParseError::at_line(
          path, line_no,
          "expected 3 numbers (x y z) or 4 (x y z reflectance), got " + std::to_string(v.size()));
    }
    points.push_back((m * Eigen::Vector3d(v[0], v[1], v[2])).cast<float>());
  });
  return points;
}

std::string threedtk_file_name(int index, const std::string& ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "scan%03d.", index);
  return buf + ext;
}

std::vector<int> list_3dtk_scans(const std::string& dir) {
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec);
  if (ec) throw std::runtime_error("cannot read folder " + dir + ": " + ec.message());
  static const std::regex kName(R"(scan(\d{3,})\.3d)");
  std::vector<int> indices;
  for (const auto& entry : it) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, match, kName)) indices.push_back(std::stoi(match[1].str()));
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

Scan read_3dtk_scan(const std::string& dir, int index, ThreeDtkPoseSource source,
                    const std::string& frames_dir) {
  const std::filesystem::path base(dir);
  Scan scan;
  scan.points = read_3dtk_points((base / threedtk_file_name(index, "3d")).string());
  if (source == ThreeDtkPoseSource::initial_pose) {
    scan.T_world_sensor = read_3dtk_pose((base / threedtk_file_name(index, "pose")).string());
  } else {
    const std::filesystem::path fdir =
        frames_dir.empty() ? base : std::filesystem::path(frames_dir);
    scan.T_world_sensor =
        read_3dtk_last_frame((fdir / threedtk_file_name(index, "frames")).string());
  }
  scan.stamp = static_cast<double>(index);  // 3DTK scans carry no time; order is all there is
  return scan;
}

}  // namespace strata::data
