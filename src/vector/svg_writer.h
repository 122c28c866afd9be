// svg_document: a Drawing as an SVG 1.1 document of a given physical size. Each group becomes a <g> of
// filled <path>s (the ink polygons, nonzero rule) in pixel units through the viewBox, on a white
// background; coordinates are written to 0.1 pixel with relative moves.
#pragma once

#include <string>

#include "vector/drawing.h"

namespace relievo {

struct SvgParams {
  float width_mm = 200.0f;  ///< printed width; the height follows the drawing's aspect ratio
};

/// The SVG text of `drawing`. @throws InputError for a drawing without a positive size.
std::string svg_document(const Drawing& drawing, const SvgParams& params = {});

}  // namespace relievo
