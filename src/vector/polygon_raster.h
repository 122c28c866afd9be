// rasterize_drawing: an anti-aliased render of a Drawing, the same shapes the SVG writer writes. Each
// polygon is filled by the nonzero rule with its exact horizontal coverage on 4 sub-scanlines per pixel
// and composited over what is there (coverage a: value ← value + a·(ink − value)), in painting order.
// even_odd_spans: the binary twin for labelling regions, the pixels whose centres a polygon holds.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"
#include "vector/drawing.h"

namespace relievo {

/// Fills one polygon of grey value `ink` (0 black, 1 white) into `image` (values in [0, 1]).
void fill_polygon(const std::vector<glm::vec2>& polygon, float ink, Image<float>* image);

/// A run of pixels [x_begin, x_end) in row y.
struct PixelSpan {
  int y = 0;
  int x_begin = 0;
  int x_end = 0;  ///< exclusive; > x_begin
};

/// The pixels of a width × height grid whose centres (x + 0.5, y + 0.5) lie inside `polygon` (implicitly
/// closed, any orientation, may intersect itself) by the even-odd rule, as disjoint runs ordered by row,
/// then by x. A centre exactly on a left edge is inside, on a right edge outside. Parts outside the grid
/// are clipped; a polygon of fewer than 3 points, or one with a non-finite coordinate, covers nothing.
/// Float arithmetic: coordinates beyond about ±1e18 px give some run, not an exact one.
std::vector<PixelSpan> even_odd_spans(const std::vector<glm::vec2>& polygon, int width, int height);

/// The drawing on white paper: drawing.width × drawing.height grey values in [0, 1] (0 = black ink).
Image<float> rasterize_drawing(const Drawing& drawing);

/// 8-bit grey of a [0, 1] image (0 → 0, 1 → 255, rounded).
Image<uint8_t> grey8(const Image<float>& image);

}  // namespace relievo
