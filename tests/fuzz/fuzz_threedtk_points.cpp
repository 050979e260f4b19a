// read_3dtk_points on arbitrary bytes: 3DTK scanNNN.3d point files.

#include <strata/data/parse_error.hpp>
#include <strata/data/threedtk_reader.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("threedtk_points", "scan000.3d", data, size);
  try {
    strata::data::read_3dtk_points(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
