// render_planar: the strokes painted flat on the canvas as textured quads with a generated bristle alpha
// ("NPR image with planar strokes", volumetric-strokes Figs. 14/18; adaptive-stylization §4.1.2.3).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "strokes/stroke.h"

namespace relievo {

struct PlanarParams {
  glm::vec3 background{1.0f};  ///< linear RGB of the bare canvas
  float opacity = 1.0f;        ///< paint opacity multiplier in (0, 1]
  float min_width_px = 1.5f;   ///< px: quads are never drawn thinner (length 1 gives width 0)
  float jitter = 0.04f;        ///< per-stroke brightness variation, ± this fraction
};

struct PlanarReport {
  size_t strokes_drawn = 0;
  double ms = 0.0;
};

struct PlanarRender {
  Image<glm::vec3> color;  ///< W×H linear RGB, paint over the background
  Image<float> alpha;      ///< W×H accumulated paint opacity in [0, 1]
  PlanarReport report;
};

/// Paints each stroke as a quad of length_px() × max(width_px(), min_width_px) centred on its position,
/// long side along its direction, textured by one of a few generated bristle alphas (streaks along the
/// stroke, ragged ends; chosen and tinted per stroke from the seed), composited "over".
///
/// Order: the painter's outside-in order of the volumetric paper — by weight descending (strokes near
/// the silhouette first), ties by index — so inner strokes lie on top of outer ones.
/// @param seed  chooses the bristle textures and the per-stroke variation
/// @throws InputError when width or height is negative or the params are out of range.
PlanarRender render_planar(const std::vector<Stroke>& strokes, int width, int height, const PlanarParams& params = {},
                           uint64_t seed = 1);

/// The fraction of nonzero-mask pixels whose accumulated alpha reaches `threshold` (1 when the mask is empty).
double painted_fraction(const PlanarRender& render, const Image<uint8_t>& mask, float threshold = 0.5f);

}  // namespace relievo
