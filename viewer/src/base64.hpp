#pragma once
// Internal: base64 (RFC 4648, with padding) of binary data, how the page carries typed arrays.

#include <cstdint>
#include <string>
#include <vector>

namespace strata::viewer::detail {

std::string base64(const std::uint8_t* data, std::size_t size);

/// The bytes of a vector of integers, little-endian (the page reads them as typed arrays).
template <typename T>
std::string base64_of(const std::vector<T>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * sizeof(T));
  for (const T v : values) {
    for (std::size_t b = 0; b < sizeof(T); ++b) {
      bytes.push_back(
          static_cast<std::uint8_t>((static_cast<std::uint64_t>(v) >> (8 * b)) & 0xffu));
    }
  }
  return base64(bytes.data(), bytes.size());
}

}  // namespace strata::viewer::detail
