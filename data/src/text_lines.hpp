#pragma once
// Internal: line-by-line parsing of whitespace-separated numeric text files with line numbers
// for the error messages.

#include <charconv>
#include <cmath>
#include <strata/data/parse_error.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace strata::data::detail {

/// Parses all numbers on one line. Throws ParseError naming file and line on a malformed token or
/// a non-finite value.
inline std::vector<double> parse_numbers(std::string_view line, const std::string& file,
                                         std::size_t line_no) {
  std::vector<double> values;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    const char* first = line.data() + i;
    const char* last = line.data() + j;
    if (*first == '+') ++first;  // from_chars rejects a leading '+', text files use it
    double v = 0.0;
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || end != last) {
      throw ParseError::at_line(file, line_no,
                                "not a number: '" + std::string(line.substr(i, j - i)) + "'");
    }
    if (!std::isfinite(v)) {
      throw ParseError::at_line(file, line_no,
                                "non-finite value: '" + std::string(line.substr(i, j - i)) + "'");
    }
    values.push_back(v);
    i = j;
  }
  return values;
}

/// Calls fn(line, line_no) for every line of `text` (1-based numbers), without the newline.
template <typename Fn>
void for_each_line(std::string_view text, Fn&& fn) {
  std::size_t line_no = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++line_no;
    fn(text.substr(start, end - start), line_no);
    start = end + 1;
  }
}

inline bool is_blank_or_comment(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

/// Line numbers (1-based) of the lines of `text` that hold data, i.e. are not blank or comments.
inline std::vector<std::size_t> record_lines(std::string_view text) {
  std::vector<std::size_t> lines;
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (!is_blank_or_comment(line)) lines.push_back(line_no);
  });
  return lines;
}

}  // namespace strata::data::detail
