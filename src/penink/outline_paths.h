// outline_paths: turns a raw outline polyline (pixel-boundary midpoints, or samples along a projected
// crease) with a tone and a contrast per point into pen strokes: resampled evenly, smoothed by a Gaussian
// along its length, given widths by the tone and contrast rules, simplified, split where too thin.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "vector/drawing.h"

namespace relievo {

/// A raw outline: points with the surface darkness beside them and the tone difference across them.
struct OutlinePolyline {
  std::vector<glm::vec2> points;  ///< pixels; a closed polyline does not repeat its first point
  std::vector<float> tone;        ///< darkness in [0, 1], one per point
  std::vector<float> contrast;    ///< |tone difference| across the line in [0, 1], one per point
  bool closed = false;
};

/// How an outline becomes strokes (InkOutlineParams resolved to pixels for one type).
struct OutlineStyle {
  float width = 2.5f;        ///< full width, pixels
  float tone_weight = 0.7f;  ///< see InkOutlineParams
  float tone_full = 0.35f;
  float contrast_weight = 0.4f;
  float contrast_full = 0.5f;
  float spacing = 0.5f;     ///< resampling distance before smoothing, pixels
  float smoothing = 1.5f;   ///< Gaussian σ, pixels (0: none)
  float simplify = 0.15f;   ///< Douglas–Peucker tolerance on (x, y, width), pixels
  float min_length = 4.0f;  ///< pieces shorter than this are dropped, pixels
  float min_width = 0.3f;   ///< pieces are split where the width falls below this, pixels
};

/// The width of an outline point of darkness `tone` and contrast `contrast`.
float outline_width(float tone, float contrast, const OutlineStyle& style);

/// The strokes of one raw outline (none when it is too short or too thin everywhere). An open polyline
/// keeps its end points where they are, so paths meeting at a junction still meet; a closed one comes
/// back with its first point repeated at the end.
std::vector<StrokePath> outline_strokes(const OutlinePolyline& line, const OutlineStyle& style);

}  // namespace relievo
