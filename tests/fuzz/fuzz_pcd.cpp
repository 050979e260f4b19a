// read_pcd on arbitrary bytes: ascii, binary and binary_compressed PCD.

#include <strata/data/parse_error.hpp>
#include <strata/data/pcd_io.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("pcd", "input.pcd", data, size);
  try {
    const strata::data::PcdCloud cloud = strata::data::read_pcd(path);
    if (cloud.points.size() != cloud.width * cloud.height) {
      strata::fuzz::broken("read_pcd returned a cloud whose size is not width x height");
    }
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
