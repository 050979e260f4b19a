// load_world on arbitrary bytes: SDFormat worlds (meshes resolve relative to the scratch folder,
// which holds none, so a mesh is a clean "mesh failed to load").

#include <strata/data/parse_error.hpp>
#include <strata/sim/world.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("sdf_world", "world.sdf", data, size);
  try {
    strata::sim::load_world(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
