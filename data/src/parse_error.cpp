#include <strata/data/parse_error.hpp>

namespace strata::data {

ParseError ParseError::at_line(const std::string& file, std::size_t line,
                               const std::string& reason) {
  return ParseError(file + ":" + std::to_string(line) + ": " + reason);
}

ParseError ParseError::at_offset(const std::string& file, std::uint64_t offset,
                                 const std::string& reason) {
  return ParseError(file + ": at byte " + std::to_string(offset) + ": " + reason);
}

ParseError ParseError::in_file(const std::string& file, const std::string& reason) {
  return ParseError(file + ": " + reason);
}

}  // namespace strata::data
