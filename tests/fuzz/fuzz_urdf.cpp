// load_robot_model on arbitrary bytes: URDF with its Gazebo ray-sensor block.

#include <strata/data/parse_error.hpp>
#include <strata/robot/robot_model.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("urdf", "robot.urdf", data, size);
  try {
    strata::robot::load_robot_model(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
