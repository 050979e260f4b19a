#pragma once
// Comma-separated numbers from the command line: "x,y", "x,y,z", "x,y,yaw", ...

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace strata::apps {

/// "a,b,c" -> numbers; `flag` names the option in errors. Spaces after a number are allowed.
inline std::vector<double> parse_numbers(const std::string& text, const std::string& flag) {
  // getline drops an empty last item: "1,0," would read as "1,0".
  if (!text.empty() && text.back() == ',') {
    throw std::invalid_argument(flag + ": '" + text + "' ends with a comma");
  }
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    double d = 0;
    try {
      d = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used > 0 && used < item.size() && item[used] == ' ') ++used;
    if (used == 0 || used != item.size() || !std::isfinite(d)) {
      throw std::invalid_argument(flag + ": '" + item + "' is not a number (in '" + text + "')");
    }
    v.push_back(d);
  }
  return v;
}

struct Position {
  double x = 0, y = 0;
  std::optional<double> z;
};

/// "x,y" or "x,y,z" in metres.
inline Position parse_position(const std::string& text, const std::string& flag) {
  const std::vector<double> v = parse_numbers(text, flag);
  if (v.size() != 2 && v.size() != 3) {
    throw std::invalid_argument(flag + " must be x,y or x,y,z in metres, got '" + text + "'");
  }
  Position p{v[0], v[1], std::nullopt};
  if (v.size() == 3) p.z = v[2];
  return p;
}

}  // namespace strata::apps
