// read_kitti_velo_to_cam on arbitrary bytes: calib.txt with its Tr: line.

#include <strata/data/kitti_poses.hpp>
#include <strata/data/parse_error.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = strata::fuzz::input_file("kitti_calib", "calib.txt", data, size);
  try {
    strata::data::read_kitti_velo_to_cam(path);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
