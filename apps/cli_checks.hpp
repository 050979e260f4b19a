#pragma once
// Checks of numeric command-line values with messages a user can read: CLI11's PositiveNumber
// and NonNegativeNumber name the range up to the largest double, all 309 digits of it.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace strata::apps {

namespace detail {
// The value as a number, or NaN when it is none (conversion errors are CLI11's to report).
inline double as_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? v : std::nan("");
}
}  // namespace detail

/// A finite number > 0.
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const double v = detail::as_number(text);
        if (std::isfinite(v) && v > 0.0) return {};
        return "must be a number > 0, got '" + text + "'";
      },
      "POSITIVE", "positive_number");
}

/// A finite number >= 0.
inline CLI::Validator non_negative_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const double v = detail::as_number(text);
        if (std::isfinite(v) && v >= 0.0) return {};
        return "must be a number >= 0, got '" + text + "'";
      },
      "NONNEGATIVE", "non_negative_number");
}

/// A seed: a whole number from 0 to 2^64 - 1 ("-1" would wrap to 2^64 - 1, a 23-digit number
/// saturate to it).
inline CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string problem =
            "must be a whole number from 0 to 18446744073709551615, got '" + text + "'";
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return problem;
        errno = 0;
        std::strtoull(text.c_str(), nullptr, 10);
        return errno == ERANGE ? problem : std::string();
      },
      "SEED", "seed_number");
}

}  // namespace strata::apps
