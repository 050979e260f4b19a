#pragma once
// Internal: the layout every map picture shares. The map from above (north up), each cell a
// k x k square, framed by a title, axis ticks in metres, a legend, a scale bar, the directions of
// x and y and the grid's resolution.

#include <Eigen/Core>
#include <functional>
#include <strata/mapping/map_export.hpp>
#include <strata/mapping/map_stats.hpp>
#include <string>
#include <vector>

#include "image.hpp"

namespace strata::mapping::picture {

struct LegendEntry {
  enum class Kind { swatch, line, dot, ring };
  Kind kind = Kind::swatch;
  Rgb colour{};
  std::string label;
  Rgb outline{0, 0, 0};  ///< Border of swatches and dots.
};

struct Legend {
  std::string title;                 ///< Names the colours, with the unit: "height [m]".
  std::function<Rgb(double)> scale;  ///< A continuous scale over [lo, hi]; empty: none.
  double lo = 0.0, hi = 1.0;
  std::function<std::string(double)> format;  ///< Tick labels of the scale; empty: %.3g.
  std::vector<LegendEntry> entries;           ///< Below the scale.
};

class MapPicture {
 public:
  /// Lays the picture out for the cells within the map's bounds.
  /// @throws std::invalid_argument (prefixed by `what`) for an empty map, a map wider than
  /// 16384 cells or invalid params.
  MapPicture(const MlsMap& map, const MapStats& stats, const PngParams& params,
             const std::string& what, std::string title, Legend legend);

  /// Fills a cell's square, grown by `grow` pixels on every side.
  void fill_cell(CellIndex c, Rgb colour, int grow = 0);
  /// The image position of world point (x, y) [m] (pixel units, subpixel).
  Eigen::Vector2d pixel(double x, double y) const;
  /// Pixels per metre of the map area.
  double pixels_per_metre() const { return static_cast<double>(k_) / resolution_; }
  /// The image, drawing clipped to the map area.
  Image& image() { return image_; }

  /// Draws the decorations and writes the PNG atomically.
  void write(const std::string& path);

 private:
  void draw_ticks();
  void draw_legend();
  void draw_scale_bar_and_axes();

  PngParams params_;
  std::string title_;
  Legend legend_;
  double resolution_;
  CellIndex lo_, hi_;  // cells at the corners of the map area
  int k_ = 1;          // pixels per cell
  int map_x0_ = 0, map_y0_ = 0, map_w_ = 0, map_h_ = 0;
  int x_label_x0_ = 0;  // where "x [m]" goes, right of the last tick label
  int legend_x0_ = 0;
  Image image_{1, 1, {255, 255, 255}};
};

/// A "nice" step (1, 2 or 5 times a power of ten) of at least `least` [m].
double nice_step(double least);

}  // namespace strata::mapping::picture
