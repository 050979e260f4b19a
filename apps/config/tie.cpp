#include "tie.hpp"

#include <sstream>
#include <vector>

namespace strata::apps::config {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// "  key: value" -> "key" and "value" (a section's line has no value).
std::string key_of(const std::string& line) {
  const auto begin = line.find_first_not_of(' ');
  const auto colon = line.find(':');
  return begin == std::string::npos || colon == std::string::npos
             ? line
             : line.substr(begin, colon - begin);
}
std::string value_of(const std::string& line) {
  const auto colon = line.find(':');
  return colon == std::string::npos || colon + 2 > line.size() ? std::string()
                                                               : line.substr(colon + 2);
}

}  // namespace

std::string tied_yaml(const std::string& a, const std::string& a_before, const std::string& b,
                      const std::string& b_before, const std::string& a_key,
                      const std::string& b_key, const std::string& source) {
  const std::vector<std::string> la = lines_of(a), la0 = lines_of(a_before), lb = lines_of(b),
                                 lb0 = lines_of(b_before);
  if (la.size() != la0.size() || la.size() != lb.size() || la.size() != lb0.size()) {
    throw std::logic_error("tied_yaml: the printings are not of one struct");
  }
  std::string merged;
  for (std::size_t i = 0; i < la.size(); ++i) {
    const bool a_changed = la[i] != la0[i], b_changed = lb[i] != lb0[i];
    if (a_changed && b_changed && la[i] != lb[i]) {
      const std::string key = key_of(la[i]);
      throw ConfigError(source + ": " + a_key + "." + key + " = " + value_of(la[i]) + " and " +
                        b_key + "." + key + " = " + value_of(lb[i]) +
                        " differ, but they are one value here; set one of them");
    }
    merged += (b_changed ? lb[i] : la[i]) + "\n";
  }
  return merged;
}

}  // namespace strata::apps::config
