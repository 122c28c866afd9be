// silhouette_lines: the silhouettes of line art (§5) as the zero contour of n·v, extracted by marching
// squares over the pixel centres, chained into polylines and smoothed into thick, slightly waved strokes.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "lineart/frame_buffer.h"
#include "vector/drawing.h"

namespace relievo {

/// The contour field: n·v on covered pixels, −1 on background and on the far side of a depth jump
/// (a covered pixel next to a nearer silhouette pixel), so occluding contours close as well.
Image<float> contour_field(const EnhancedFrameBuffer& frame);

/// Polylines of the zero contour of `field` by marching squares (corners at pixel centres, crossings
/// interpolated linearly, saddles resolved by the cell's mean), chained through shared cell edges.
/// Closed loops repeat their first point at the end.
std::vector<std::vector<glm::vec2>> zero_contours(const Image<float>& field);

struct SilhouetteStrokeParams {
  float width = 2.5f;           ///< mean stroke width, pixels
  float wave_amplitude = 0.3f;  ///< relative width variation along the stroke
  float wave_length = 40.0f;    ///< pixels per period of the width variation (and half the waviness')
  float waviness = 0.35f;       ///< sideways displacement amplitude of the waved line, pixels
  int smoothing = 4;            ///< Laplacian smoothing passes (λ = 0.5) over the contour polygon
  float min_length = 6.0f;      ///< contours shorter than this (pixels) are dropped
  float spacing = 1.5f;         ///< resampling distance along the smoothed contour, pixels
};

/// The silhouette strokes: contours smoothed, resampled, displaced sideways by a slow wave and given a
/// waved width that tapers at open ends; the wave phases come from `seed`.
std::vector<StrokePath> silhouette_strokes(const std::vector<std::vector<glm::vec2>>& contours,
                                           const SilhouetteStrokeParams& params, uint64_t seed);

}  // namespace relievo
