#pragma once
// Shared by the test suites: reading a PNG (libpng) and counting its colours.

#include <png.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace strata::test {

using Rgb = std::array<int, 3>;

/// An 8-bit RGB image.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                           static_cast<std::size_t>(x)) *
                          3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Reads any PNG as 8-bit RGB (alpha composed onto black). @throws std::runtime_error.
inline RgbImage read_png(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    throw std::runtime_error(path + ": " + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    throw std::runtime_error(path + ": " + image.message);
  }
  return out;
}

/// L1 distance of two colours.
inline int colour_distance(const Rgb& a, const Rgb& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

/// Pixels of [x0, x1) x [y0, y1) within `tolerance` (L1) of `colour`.
inline std::size_t count_colour(const RgbImage& img, const Rgb& colour, int tolerance, int x0 = 0,
                                int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = img.width;
  if (y1 < 0) y1 = img.height;
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += colour_distance(img.at(x, y), colour) <= tolerance;
  }
  return n;
}

}  // namespace strata::test
