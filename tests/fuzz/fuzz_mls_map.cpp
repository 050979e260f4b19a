// load_map on arbitrary bytes: .mls map files. The checksum would stop nearly every mutation at
// the first check, so each input is also loaded with its last four bytes replaced by the CRC32
// of the rest: the body checks then see the mutated header and tiles.

#include <zlib.h>

#include <cstring>
#include <strata/data/parse_error.hpp>
#include <strata/mapping/map_file.hpp>
#include <vector>

#include "fuzz_input.hpp"

namespace {

void load(const std::string& path) {
  try {
    strata::mapping::load_map(path);
  } catch (const strata::data::ParseError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  load(strata::fuzz::input_file("mls_map", "map.mls", data, size));
  if (size < 4) return 0;
  std::vector<std::uint8_t> fixed(data, data + size);
  const auto crc = static_cast<std::uint32_t>(
      crc32(crc32(0L, Z_NULL, 0), fixed.data(), static_cast<uInt>(size - 4)));
  std::memcpy(fixed.data() + size - 4, &crc, 4);
  load(strata::fuzz::input_file("mls_map", "map.mls", fixed.data(), fixed.size()));
  return 0;
}
