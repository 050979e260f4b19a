#pragma once
/// @file The one exception type for malformed input files.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace strata::data {

/// Thrown by every reader on malformed input. what() is one line naming the file and the line
/// (text formats) or byte offset (binary formats): "scan000.3d:17: expected 3 numbers".
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;

  /// "<file>:<line>: <reason>"
  static ParseError at_line(const std::string& file, std::size_t line, const std::string& reason);
  /// "<file>: at byte <offset>: <reason>"
  static ParseError at_offset(const std::string& file, std::uint64_t offset,
                              const std::string& reason);
  /// "<file>: <reason>"
  static ParseError in_file(const std::string& file, const std::string& reason);
};

}  // namespace strata::data
