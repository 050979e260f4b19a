// read_g2o on arbitrary bytes: 3D (VERTEX_SE3:QUAT, EDGE_SE3:QUAT) and 2D (VERTEX_SE2, EDGE_SE2)
// pose graphs. A graph the reader accepts must be one validate() accepts: the solver and the
// report trust it.

#include <strata/data/parse_error.hpp>
#include <strata/estimation/g2o_io.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("g2o", "input.g2o", data, size);
  try {
    std::vector<std::string> warnings;
    const strata::estimation::PoseGraph graph = strata::estimation::read_g2o(path, &warnings);
    const std::string problem = strata::estimation::validate(graph);
    if (!problem.empty()) strata::fuzz::broken("read_g2o returned an invalid graph: " + problem);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
