// read_3dtk_last_frame on arbitrary bytes: 3DTK scanNNN.frames (16 matrix entries and a tag).
// What it returns must be a rigid transform: callers invert it as one.

#include <strata/data/parse_error.hpp>
#include <strata/data/threedtk_reader.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      strata::fuzz::input_file("threedtk_frames", "scan000.frames", data, size);
  try {
    const Eigen::Isometry3d T = strata::data::read_3dtk_last_frame(path);
    const Eigen::Matrix3d R = T.linear();
    if (!T.matrix().allFinite() ||
        !(R * R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-2)) {
      strata::fuzz::broken("read_3dtk_last_frame returned a transform that is not rigid");
    }
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
