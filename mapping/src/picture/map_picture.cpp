#include "map_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>

#include "bitmap_font.hpp"

namespace strata::mapping::picture {
namespace {

constexpr int kMargin = 16;
constexpr int kScale = 2;                     // labels: 10 x 14 px glyphs
constexpr int kTitleScale = 3;                // the title: 15 x 21 px glyphs
constexpr int kLine = kGlyphHeight * kScale;  // height of a label line [px]
constexpr int kBarHeight = 200;               // legend colour bar [px]
constexpr Rgb kInk{30, 30, 30};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kNoPatch{235, 235, 235};

/// The largest nice value (1, 2 or 5 times a power of ten) not above x.
double nice_floor(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= x * (1 + 1e-9)) return m * p;
  }
  return p;
}

std::string metres(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

std::string default_format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

int legend_width(const Legend& l) {
  int w = std::max(180, text_width(l.title, kScale));
  for (const LegendEntry& e : l.entries) w = std::max(w, 26 + text_width(e.label, kScale));
  if (l.scale) {
    const auto fmt = l.format ? l.format : default_format;
    for (int i = 0; i <= 4; ++i)
      w = std::max(w, 34 + text_width(fmt(l.lo + (l.hi - l.lo) * i / 4.0), kScale));
  }
  return w;
}

int legend_height(const Legend& l) {
  int h = kLine + 16;
  if (l.scale) h += kBarHeight + 16;
  return h + static_cast<int>(l.entries.size()) * 22;
}

}  // namespace

double nice_step(double least) {
  const double p = std::pow(10.0, std::floor(std::log10(least)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= least * (1 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

MapPicture::MapPicture(const MlsMap& map, const MapStats& stats, const PngParams& params,
                       const std::string& what, std::string title, Legend legend)
    : params_(params),
      title_(std::move(title)),
      legend_(std::move(legend)),
      resolution_(map.resolution()) {
  if (const std::string e = validate(params); !e.empty())
    throw std::invalid_argument(what + ": " + e);
  if (stats.patches == 0) throw std::invalid_argument(what + ": the map is empty");
  const double r = map.resolution();
  lo_ = map.cell_at(stats.min.x() + 0.5 * r, stats.min.y() + 0.5 * r);
  hi_ = map.cell_at(stats.max.x() - 0.5 * r, stats.max.y() - 0.5 * r);
  const int w = hi_.x - lo_.x + 1, h = hi_.y - lo_.y + 1;
  constexpr int kMaxSide = 16384;
  if (w > kMaxSide || h > kMaxSide) {
    throw std::invalid_argument(what + ": map is " + std::to_string(w) + " x " + std::to_string(h) +
                                " cells, more than " + std::to_string(kMaxSide) + " a side");
  }
  k_ = std::max(1, (params.min_long_side + std::max(w, h) - 1) / std::max(w, h));
  map_w_ = w * k_;
  map_h_ = h * k_;
  if (!params.decorations) {
    image_ = Image(map_w_, map_h_, kNoPatch);
    return;
  }
  // Left of the map: the y tick labels, as wide as the widest.
  const double step = nice_step(80.0 / pixels_per_metre());
  int label_w = text_width("y [m]", kScale);
  for (double v = std::ceil(lo_.y * r / step) * step; v <= (hi_.y + 1) * r; v += step)
    label_w = std::max(label_w, text_width(metres(v, step), kScale));
  int x_label_w = 0;
  for (double v = std::ceil(lo_.x * r / step) * step; v <= (hi_.x + 1) * r; v += step)
    x_label_w = std::max(x_label_w, text_width(metres(v, step), kScale));
  map_x0_ = kMargin + label_w + 12;
  map_y0_ = kMargin + kGlyphHeight * kTitleScale + kLine + 20;
  x_label_x0_ = map_x0_ + map_w_ + x_label_w / 2 + 10;
  legend_x0_ = x_label_x0_ + text_width("x [m]", kScale) + 24;
  const int width = legend_x0_ + legend_width(legend_) + kMargin;
  const int bottom = map_y0_ + map_h_ + 48 + 48 + kMargin;
  const int height = std::max(bottom, map_y0_ + legend_height(legend_) + kMargin);
  image_ = Image(width, height, kWhite);
  image_.fill_rect(map_x0_, map_y0_, map_w_, map_h_, kNoPatch);
  image_.set_clip(map_x0_, map_y0_, map_w_, map_h_);
}

void MapPicture::fill_cell(CellIndex c, Rgb colour, int grow) {
  const int x = map_x0_ + (c.x - lo_.x) * k_, y = map_y0_ + (hi_.y - c.y) * k_;
  image_.fill_rect(x - grow, y - grow, k_ + 2 * grow, k_ + 2 * grow, colour);
}

Eigen::Vector2d MapPicture::pixel(double x, double y) const {
  const double ppm = pixels_per_metre();
  return {map_x0_ + (x - lo_.x * resolution_) * ppm,
          map_y0_ + ((hi_.y + 1) * resolution_ - y) * ppm};
}

void MapPicture::write(const std::string& path) {
  if (params_.decorations) {
    image_.reset_clip();
    image_.frame_rect(map_x0_ - 1, map_y0_ - 1, map_w_ + 2, map_h_ + 2, kInk);
    draw_text(image_, kMargin, kMargin, title_, kTitleScale, kInk);
    draw_ticks();
    draw_legend();
    draw_scale_bar_and_axes();
  }
  data::write_file_atomically(path, image_.encode_png());
}

void MapPicture::draw_ticks() {
  const double r = resolution_, step = nice_step(80.0 / pixels_per_metre());
  const int bottom = map_y0_ + map_h_;
  int last_right = -1000;
  for (double v = std::ceil(lo_.x * r / step) * step; v <= (hi_.x + 1) * r + 1e-9; v += step) {
    const int px = static_cast<int>(std::lround(pixel(v, 0).x()));
    image_.fill_rect(px, bottom, 1, 6, kInk);
    const std::string s = metres(v, step);
    const int x = px - text_width(s, kScale) / 2;
    if (x > last_right + 8) {
      draw_text(image_, x, bottom + 10, s, kScale, kInk);
      last_right = x + text_width(s, kScale);
    }
  }
  draw_text(image_, x_label_x0_, bottom + 10, "x [m]", kScale, kInk);
  int last_top = 1 << 30;
  for (double v = std::ceil(lo_.y * r / step) * step; v <= (hi_.y + 1) * r + 1e-9; v += step) {
    const int py = static_cast<int>(std::lround(pixel(0, v).y()));
    image_.fill_rect(map_x0_ - 6, py, 6, 1, kInk);
    const std::string s = metres(v, step);
    const int y = py - kLine / 2;
    if (y + kLine + 4 < last_top) {
      draw_text(image_, map_x0_ - 10 - text_width(s, kScale), y, s, kScale, kInk);
      last_top = y;
    }
  }
  draw_text(image_, map_x0_ - 10 - text_width("y [m]", kScale), map_y0_ - kLine - 12, "y [m]",
            kScale, kInk);
}

void MapPicture::draw_legend() {
  const int x = legend_x0_;
  int y = map_y0_;
  draw_text(image_, x, y, legend_.title, kScale, kInk);
  y += kLine + 16;
  if (legend_.scale) {
    const auto fmt = legend_.format ? legend_.format : default_format;
    for (int row = 0; row < kBarHeight; ++row) {
      const double f = 1.0 - (row + 0.5) / kBarHeight;
      image_.fill_rect(x, y + row, 24, 1,
                       legend_.scale(legend_.lo + (legend_.hi - legend_.lo) * f));
    }
    image_.frame_rect(x - 1, y - 1, 26, kBarHeight + 2, kInk);
    for (int i = 0; i <= 4; ++i) {
      const int row = (kBarHeight - 1) * (4 - i) / 4;
      image_.fill_rect(x + 25, y + row, 5, 1, kInk);
      draw_text(image_, x + 34, y + row - kLine / 2,
                fmt(legend_.lo + (legend_.hi - legend_.lo) * i / 4.0), kScale, kInk);
    }
    y += kBarHeight + 16;
  }
  for (const LegendEntry& e : legend_.entries) {
    const int cy = y + kLine / 2;
    switch (e.kind) {
      case LegendEntry::Kind::swatch:
        image_.fill_rect(x, y, 18, kLine, e.outline);
        image_.fill_rect(x + 1, y + 1, 16, kLine - 2, e.colour);
        break;
      case LegendEntry::Kind::line:
        image_.line(x, cy, x + 18, cy, 3.0, e.colour);
        break;
      case LegendEntry::Kind::dot:
        image_.disc(x + 9, cy, 5.0, e.outline);
        image_.disc(x + 9, cy, 3.5, e.colour);
        break;
      case LegendEntry::Kind::ring:
        image_.disc(x + 9, cy, 7.0, e.colour);
        image_.disc(x + 9, cy, 4.5, kWhite);
        break;
    }
    draw_text(image_, x + 26, y, e.label, kScale, kInk);
    y += 22;
  }
}

void MapPicture::draw_scale_bar_and_axes() {
  const double ppm = pixels_per_metre();
  const double length = nice_floor(std::min(240.0, std::max(60.0, 0.3 * map_w_)) / ppm);
  const int px = std::max(2, static_cast<int>(std::lround(length * ppm)));
  const int y = map_y0_ + map_h_ + 48, x = map_x0_;
  image_.fill_rect(x, y, px, 8, kInk);
  image_.fill_rect(x + px / 2, y + 1, px - px / 2 - 1, 6, kWhite);
  draw_text(image_, x, y + 12, "0", kScale, kInk);
  const std::string label = metres(length, length) + " m";
  draw_text(image_, x + px - text_width(label, kScale) / 2, y + 12, label, kScale, kInk);

  // The directions of x and y, then the grid.
  const int ax = x + px + text_width(label, kScale) / 2 + 40, ay = y + 40;
  image_.line(ax, ay, ax + 36, ay, 2.0, kInk);
  image_.line(ax + 36, ay, ax + 29, ay - 5, 2.0, kInk);
  image_.line(ax + 36, ay, ax + 29, ay + 5, 2.0, kInk);
  draw_text(image_, ax + 40, ay - kLine / 2, "x", kScale, kInk);
  image_.line(ax, ay, ax, ay - 36, 2.0, kInk);
  image_.line(ax, ay - 36, ax - 5, ay - 29, 2.0, kInk);
  image_.line(ax, ay - 36, ax + 5, ay - 29, 2.0, kInk);
  draw_text(image_, ax + 8, ay - 40, "y", kScale, kInk);
  char grid[64];
  std::snprintf(grid, sizeof grid, "grid %g m", resolution_);
  draw_text(image_, ax + 70, y, grid, kScale, kInk);
  std::snprintf(grid, sizeof grid, "1 cell = %d x %d px", k_, k_);
  draw_text(image_, ax + 70, y + kLine + 6, grid, kScale, kInk);
}

}  // namespace strata::mapping::picture
