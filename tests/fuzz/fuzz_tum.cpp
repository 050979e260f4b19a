// read_tum on arbitrary bytes: TUM trajectories (stamp tx ty tz qx qy qz qw).

#include <strata/data/parse_error.hpp>
#include <strata/data/trajectory.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("tum", "input.tum", data, size);
  try {
    strata::data::read_tum(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
