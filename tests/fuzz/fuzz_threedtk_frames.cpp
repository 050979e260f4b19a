// read_3dtk_last_frame on arbitrary bytes: 3DTK scanNNN.frames (16 matrix entries and a tag).

#include <strata/data/parse_error.hpp>
#include <strata/data/threedtk_reader.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      strata::fuzz::input_file("threedtk_frames", "scan000.frames", data, size);
  try {
    strata::data::read_3dtk_last_frame(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
