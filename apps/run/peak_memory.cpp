#include "peak_memory.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace strata::apps {

std::optional<std::size_t> peak_memory_bytes() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    std::size_t kib = 0;
    std::string unit;
    if (fields >> kib >> unit && unit == "kB") return kib * 1024;
  }
  return std::nullopt;
}

}  // namespace strata::apps
