#pragma once
// Internal: a built-in 5 x 7 bitmap font with descenders (printable ASCII) for the labels of the
// map pictures.

#include <string>

#include "image.hpp"

namespace strata::mapping::picture {

/// Width of a glyph cell and height of a line at scale 1, spacing and descenders included [px].
inline constexpr int kGlyphAdvance = 6;
inline constexpr int kGlyphHeight = 9;

/// Width of `text` at `scale` [px]; characters outside printable ASCII draw as '?'.
int text_width(const std::string& text, int scale);

/// Draws `text` with its top-left corner at (x, y), each font pixel a scale x scale square.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb colour);

}  // namespace strata::mapping::picture
