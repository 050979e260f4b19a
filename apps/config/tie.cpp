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

// The path of each line's key within the printing ("cost.max_step"), from its indentation
// (print_yaml indents a section's keys by two spaces).
std::vector<std::string> paths_of(const std::vector<std::string>& lines) {
  std::vector<std::string> paths, stack;
  for (const std::string& line : lines) {
    const std::size_t depth = line.find_first_not_of(' ') / 2;
    stack.resize(std::min(stack.size(), depth));
    std::string path;
    for (const std::string& s : stack) path += s + ".";
    path += key_of(line);
    paths.push_back(path);
    if (value_of(line).empty()) stack.push_back(key_of(line));
  }
  return paths;
}

}  // namespace

std::string tied_yaml(const std::string& a, const std::string& b, const std::string& a_key,
                      const std::string& b_key, const KeySet& given, const std::string& source) {
  const std::vector<std::string> la = lines_of(a), lb = lines_of(b);
  if (la.size() != lb.size())
    throw std::logic_error("tied_yaml: the printings are not of one struct");
  const std::vector<std::string> paths = paths_of(la);
  std::string merged;
  for (std::size_t i = 0; i < la.size(); ++i) {
    const bool a_given = given.count(a_key + "." + paths[i]) > 0;
    const bool b_given = given.count(b_key + "." + paths[i]) > 0;
    if (a_given && b_given && la[i] != lb[i]) {
      throw ConfigError(source + ": " + a_key + "." + paths[i] + " = " + value_of(la[i]) + " and " +
                        b_key + "." + paths[i] + " = " + value_of(lb[i]) +
                        " differ, but they are one value here; set one of them");
    }
    merged += (b_given ? lb[i] : la[i]) + "\n";
  }
  return merged;
}

}  // namespace strata::apps::config
