#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>

namespace strata::mapping {

std::string position_text(const Eigen::Vector3d& p) {
  char buf[96];
  const bool large = p.cwiseAbs().maxCoeff() >= 1e6;  // NaN compares false: fixed notation
  std::snprintf(buf, sizeof buf, large ? "(%.3g, %.3g, %.3g)" : "(%.2f, %.2f, %.2f)", p.x(), p.y(),
                p.z());
  return buf;
}

std::string value_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string range_problem(const MlsMap& map, const Eigen::Vector3d& p, const std::string& what) {
  if (!p.allFinite()) return what + " " + position_text(p) + " is not finite";
  if (!in_range(map, p.x(), p.y())) {
    char range[32];
    std::snprintf(range, sizeof range, "%.3g", max_coordinate(map));
    return what + " " + position_text(p) + " lies beyond the map's range of +-" + range + " m";
  }
  return {};
}

void check_in_range(const MlsMap& map, const Eigen::Vector3d& p, const std::string& what,
                    const std::string& context) {
  const std::string problem = range_problem(map, p, what);
  if (!problem.empty()) throw std::invalid_argument(context + ": " + problem);
}

}  // namespace strata::mapping
