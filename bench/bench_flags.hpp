#pragma once
// Command-line flags of the benchmark programs: "--name value" pairs and "--name" switches.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace strata::bench {

#ifdef STRATA_DEFAULT_DATA_DIR
/// The shared data folder: STRATA_DATA_DIR, else the path CMake compiled in.
inline std::string default_data_dir() {
  const char* env = std::getenv("STRATA_DATA_DIR");
  return env && *env ? env : STRATA_DEFAULT_DATA_DIR;
}
#endif

class Flags {
 public:
  /// `values`: flags taking a value, with their defaults; `switches`: flags without one.
  Flags(int argc, char** argv, std::vector<std::pair<std::string, std::string>> values,
        std::vector<std::string> switches = {})
      : values_(std::move(values)), switches_(std::move(switches)), set_(switches_.size(), false) {
    for (int i = 1; i < argc && ok_; ++i) {
      const std::string a = argv[i];
      ok_ = false;
      for (auto& [name, value] : values_) {
        if (a == name && i + 1 < argc) {
          value = argv[++i];
          ok_ = true;
        }
      }
      for (std::size_t k = 0; k < switches_.size(); ++k) {
        if (a == switches_[k]) set_[k] = ok_ = true;
      }
      if (!ok_) bad_ = a;
    }
  }

  /// False after an unknown flag or a missing value; usage() says what is accepted.
  bool ok() const { return ok_; }
  /// "<program>: unknown argument 'X' (usage: <program> [--a A] ...)", for stderr.
  std::string usage(const std::string& program) const {
    std::string u = program + ": unknown argument '" + bad_ + "' (usage: " + program;
    for (const auto& [name, value] : values_) u += " [" + name + " " + value + "]";
    for (const auto& name : switches_) u += " [" + name + "]";
    return u + ")";
  }

  std::string text(const std::string& name) const {
    for (const auto& [n, v] : values_) {
      if (n == name) return v;
    }
    return {};
  }
  int integer(const std::string& name) const { return std::atoi(text(name).c_str()); }
  double real(const std::string& name) const { return std::atof(text(name).c_str()); }
  bool has(const std::string& name) const {
    for (std::size_t k = 0; k < switches_.size(); ++k) {
      if (switches_[k] == name) return set_[k];
    }
    return false;
  }

 private:
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> switches_;
  std::vector<bool> set_;
  bool ok_ = true;
  std::string bad_;
};

}  // namespace strata::bench
