#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/trajectory.hpp>

#include "text_lines.hpp"

namespace strata::data {

Trajectory read_tum(const std::string& path) {
  const std::string text = read_file(path);
  Trajectory trajectory;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (detail::is_blank_or_comment(line)) return;
    const std::vector<double> v = detail::parse_numbers(line, path, line_no);
    if (v.size() != 8) {
      throw ParseError::at_line(
          path, line_no,
          "expected 8 numbers (stamp tx ty tz qx qy qz qw), got " + std::to_string(v.size()));
    }
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw ParseError::at_line(path, line_no, "quaternion is not unit length");
    }
    if (std::abs(q.norm() - 1.0) > 1e-9) q.normalize();  // keep exact values exact
    if (!trajectory.poses.empty() && v[0] < trajectory.poses.back().stamp) {
      throw ParseError::at_line(path, line_no, "stamp goes backwards");
    }
    trajectory.poses.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3]), q});
  });
  return trajectory;
}

void write_tum(const std::string& path, const Trajectory& trajectory) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# stamp tx ty tz qx qy qz qw\n";
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (const StampedPose& p : trajectory.poses) {
      const Eigen::Vector3d& t = p.position;
      const Eigen::Quaterniond& q = p.orientation;
      out << p.stamp << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y()
          << ' ' << q.z() << ' ' << q.w() << '\n';
    }
  });
}

}  // namespace strata::data
