// read_kitti_poses and read_kitti_times on arbitrary bytes: poses/NN.txt and times.txt.

#include <strata/data/kitti_poses.hpp>
#include <strata/data/parse_error.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("kitti_poses", "poses.txt", data, size);
  try {
    strata::data::read_kitti_poses(path);
  } catch (const strata::data::ParseError&) {
  }
  try {
    strata::data::read_kitti_times(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
