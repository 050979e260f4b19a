#pragma once
// Internal: an RGB image with the few drawing primitives the map pictures need, and its PNG
// encoding.

#include <cstdint>
#include <strata/mapping/colour_scale.hpp>
#include <string>
#include <vector>

namespace strata::mapping::picture {

class Image {
 public:
  Image(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }

  /// Restricts drawing to [x0, x0 + w) x [y0, y0 + h) (clipped to the image) until reset.
  void set_clip(int x0, int y0, int w, int h);
  void reset_clip() { set_clip(0, 0, width_, height_); }

  /// Sets a pixel; pixels outside the clip rectangle are ignored.
  void set(int x, int y, Rgb c) {
    if (x < clip_x0_ || y < clip_y0_ || x >= clip_x1_ || y >= clip_y1_) return;
    std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                             static_cast<std::size_t>(x)) *
                            3];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  Rgb get(int x, int y) const;

  /// Fills [x0, x0 + w) x [y0, y0 + h), clipped.
  void fill_rect(int x0, int y0, int w, int h, Rgb c);
  /// A one-pixel outline of the same rectangle.
  void frame_rect(int x0, int y0, int w, int h, Rgb c);
  /// A line of the given width [px] between two points (subpixel coordinates).
  void line(double x0, double y0, double x1, double y1, double width, Rgb c);
  /// A filled disc.
  void disc(double cx, double cy, double radius, Rgb c);

  /// PNG bytes (8-bit RGB). @throws std::runtime_error when libpng fails.
  std::string encode_png() const;

 private:
  int width_, height_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_ = 0, clip_y1_ = 0;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace strata::mapping::picture
