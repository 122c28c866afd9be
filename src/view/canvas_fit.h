// CanvasFit: a canvas of W × H pixels fitted, centred and whole, into a viewport (the planar strokes and
// the line art show their canvas this way), and the way back from a cursor to canvas pixels.
#pragma once

#include <glm/glm.hpp>

namespace relievo::view {

struct CanvasFit {
  glm::mat4 canvas_to_clip{1.0f};  ///< canvas pixels (origin top-left, y down) → clip space
  glm::vec2 scale{1.0f};           ///< the canvas's share of the viewport per axis, at most 1

  /// The canvas pixel under a point of the viewport (pixels, origin top-left, viewport `size`).
  glm::vec2 canvas_point(glm::vec2 local, glm::vec2 size) const;
  /// Canvas pixels per viewport pixel.
  float canvas_per_pixel(glm::vec2 size) const;
};

/// The fit of `canvas` (pixels, both > 0) into a viewport of `aspect` (width / height).
CanvasFit fit_canvas(glm::ivec2 canvas, float aspect);

}  // namespace relievo::view
