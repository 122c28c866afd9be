// line_integral_convolution: the LIC image of a direction field (Cabral & Leedom 1993), as the line-art
// paper's interface shows the maximum-curvature field under the segmentation (Rössl & Kobbelt §5, Fig. 2):
// seeded white noise averaged along the field's streamline through every pixel, so the picture streaks
// where the field flows coherently and turns to speckle where it does not.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "core/image.h"

namespace relievo {

struct LicParams {
  float length = 10.0f;  ///< streamline length each way from the pixel (box kernel half-length), pixels
  float spread = 0.2f;   ///< standard deviation of the grey values about mid-grey (before clamping)
  int max_width = 512;   ///< a wider field is convolved on a grid reduced by f×f blocks (f the smallest
                         ///< power of two within this width; the block's centre pixel, length / f) and
                         ///< interpolated back: the aid image keeps its look at a fraction of the cost;
                         ///< >= 16
};

/// The LIC of `field` (sign-free unit directions, zero where there is none) over the pixels `mask` covers
/// (not kBackground): each streamline (trace_streamline, 1-pixel Euler steps) stays on its own pixel's
/// mask value. Grey values in [0, 1], 1 (white) where the mask has nothing; the noise comes from `seed`,
/// so the same field and seed give the same image.
/// @throws InputError when the field and the mask differ in size, length is not in [1, 256] or max_width
///         is below 16.
Image<float> line_integral_convolution(const Image<glm::vec2>& field, const Image<int32_t>& mask,
                                       uint64_t seed, const LicParams& params = {});

}  // namespace relievo
