// read_vtk_points on arbitrary bytes: legacy ASCII VTK polydata.

#include <strata/data/parse_error.hpp>
#include <strata/data/vtk_reader.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("vtk", "input.vtk", data, size);
  try {
    strata::data::read_vtk_points(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
