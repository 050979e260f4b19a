#pragma once
// "x,y" or "x,y,z" from the command line.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace strata::apps {

struct Position {
  double x = 0, y = 0;
  std::optional<double> z;
};

inline Position parse_position(const std::string& text, const std::string& flag) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    std::size_t used = 0;
    double d = 0;
    try {
      d = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(d)) {
      throw std::invalid_argument(flag + " must be x,y or x,y,z in metres, got '" + text + "'");
    }
    v.push_back(d);
  }
  if (v.size() != 2 && v.size() != 3) {
    throw std::invalid_argument(flag + " must be x,y or x,y,z in metres, got '" + text + "'");
  }
  Position p{v[0], v[1], std::nullopt};
  if (v.size() == 3) p.z = v[2];
  return p;
}

}  // namespace strata::apps
