// read_3dtk_pose on arbitrary bytes: 3DTK scanNNN.pose initial poses.

#include <strata/data/parse_error.hpp>
#include <strata/data/threedtk_reader.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("threedtk_pose", "scan000.pose", data, size);
  try {
    strata::data::read_3dtk_pose(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
