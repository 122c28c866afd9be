// rasterize_drawing: an anti-aliased render of a Drawing, the same shapes the SVG writer writes. Each
// polygon is filled by the nonzero rule with its exact horizontal coverage on 4 sub-scanlines per pixel
// and composited over what is there (coverage a: value ← value + a·(ink − value)), in painting order.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"
#include "vector/drawing.h"

namespace relievo {

/// Fills one polygon of grey value `ink` (0 black, 1 white) into `image` (values in [0, 1]).
void fill_polygon(const std::vector<glm::vec2>& polygon, float ink, Image<float>* image);

/// The drawing on white paper: drawing.width × drawing.height grey values in [0, 1] (0 = black ink).
Image<float> rasterize_drawing(const Drawing& drawing);

/// 8-bit grey of a [0, 1] image (0 → 0, 1 → 255, rounded).
Image<uint8_t> grey8(const Image<float>& image);

}  // namespace relievo
