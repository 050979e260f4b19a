// read_kitti_bin on arbitrary bytes, in each of its three layouts.

#include <strata/data/kitti_reader.hpp>
#include <strata/data/parse_error.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using strata::data::KittiLayout;
  const std::string path = strata::fuzz::input_file("kitti_bin", "000000.bin", data, size);
  for (KittiLayout layout : {KittiLayout::automatic, KittiLayout::xyz, KittiLayout::xyzi}) {
    try {
      strata::data::read_kitti_bin(path, layout);
    } catch (const strata::data::ParseError&) {
    }
  }
  return 0;
}
