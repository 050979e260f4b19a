// print_yaml(): a Visitor that writes each visited field as one YAML line, nested by indentation.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "yaml_config.hpp"

namespace strata::apps::config {
namespace {

// The fewest significant digits that read back to exactly `v` (strtod / strtof, as yaml-cpp's
// stream conversion does).
template <class T>
std::string shortest(T v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[40];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    const T back = std::is_same_v<T, float> ? static_cast<T>(std::strtof(buf, nullptr))
                                            : static_cast<T>(std::strtod(buf, nullptr));
    if (back == v) break;
  }
  // Whole numbers up to 1e15 without an exponent: 40, not 4e+01.
  const double a = std::abs(static_cast<double>(v));
  if (a >= 1.0 && a < 1e15)
    digits = std::max(digits, static_cast<int>(std::floor(std::log10(a))) + 1);
  std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
  return buf;
}

// Double-quoted, so that any text (empty, "yes", "1.5", "a: b") reads back as that string.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

class YamlPrinter final : public Visitor {
 public:
  std::string text;

  void value(const char* key, double& v) override { line(key, shortest(v)); }
  void value(const char* key, float& v) override { line(key, shortest(v)); }
  void value(const char* key, int& v) override { line(key, std::to_string(v)); }
  void value(const char* key, std::uint32_t& v) override { line(key, std::to_string(v)); }
  void value(const char* key, std::uint64_t& v) override { line(key, std::to_string(v)); }
  void value(const char* key, bool& v) override { line(key, v ? "true" : "false"); }
  void value(const char* key, std::string& v) override { line(key, quoted(v)); }
  void value(const char* key, std::vector<double>& v) override {
    std::string list;
    for (const double x : v) list += (list.empty() ? "" : ", ") + shortest(x);
    line(key, "[" + list + "]");
  }

 protected:
  void choice(const char* key, std::string& v, const std::vector<std::string>&) override {
    line(key, v);
  }
  void begin_section(const char* key) override {
    line(key, "");
    ++depth_;
  }
  void end_section(const std::string&) override { --depth_; }

 private:
  void line(const char* key, const std::string& v) {
    text += std::string(2 * static_cast<std::size_t>(depth_), ' ') + key + ":" +
            (v.empty() ? "" : " " + v) + "\n";
  }
  int depth_ = 0;
};

}  // namespace

std::string print_yaml(const Walk& walk) {
  YamlPrinter printer;
  walk(printer);
  return printer.text;
}

}  // namespace strata::apps::config
