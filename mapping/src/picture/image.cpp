#include "image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace strata::mapping::picture {
namespace {

void png_write_to_string(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}

}  // namespace

Image::Image(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("Image: size must be positive, got " + std::to_string(width) +
                                " x " + std::to_string(height));
  }
  reset_clip();
  rgb_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = background[0];
    rgb_[i + 1] = background[1];
    rgb_[i + 2] = background[2];
  }
}

void Image::set_clip(int x0, int y0, int w, int h) {
  clip_x0_ = std::max(0, x0);
  clip_y0_ = std::max(0, y0);
  clip_x1_ = std::min(width_, x0 + w);
  clip_y1_ = std::min(height_, y0 + h);
}

Rgb Image::get(int x, int y) const {
  const std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                                 static_cast<std::size_t>(x)) *
                                3];
  return {p[0], p[1], p[2]};
}

void Image::fill_rect(int x0, int y0, int w, int h, Rgb c) {
  const int xa = std::max(clip_x0_, x0), xb = std::min(clip_x1_, x0 + w);
  const int ya = std::max(clip_y0_, y0), yb = std::min(clip_y1_, y0 + h);
  for (int y = ya; y < yb; ++y) {
    for (int x = xa; x < xb; ++x) set(x, y, c);
  }
}

void Image::frame_rect(int x0, int y0, int w, int h, Rgb c) {
  fill_rect(x0, y0, w, 1, c);
  fill_rect(x0, y0 + h - 1, w, 1, c);
  fill_rect(x0, y0, 1, h, c);
  fill_rect(x0 + w - 1, y0, 1, h, c);
}

void Image::line(double x0, double y0, double x1, double y1, double width, Rgb c) {
  // Every pixel whose centre lies within width / 2 of the segment.
  const double r = 0.5 * width;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1) - r));
  const int xb = static_cast<int>(std::ceil(std::max(x0, x1) + r));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1) - r));
  const int yb = static_cast<int>(std::ceil(std::max(y0, y1) + r));
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = std::max(clip_y0_, ya); y <= std::min(clip_y1_ - 1, yb); ++y) {
    for (int x = std::max(clip_x0_, xa); x <= std::min(clip_x1_ - 1, xb); ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey <= r * r) set(x, y, c);
    }
  }
}

void Image::disc(double cx, double cy, double radius, Rgb c) {
  line(cx, cy, cx, cy, 2.0 * radius, c);
}

std::string Image::encode_png() const {
  std::string encoded;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("cannot initialise libpng");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed encoding an image");
  }
  png_set_write_fn(png, &encoded, png_write_to_string, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width_), static_cast<png_uint_32>(height_), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    png_write_row(png, const_cast<png_bytep>(&rgb_[static_cast<std::size_t>(y) * row]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return encoded;
}

}  // namespace strata::mapping::picture
