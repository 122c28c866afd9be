// silhouette: the pixels of a G-buffer on a visible contour: the coverage boundary, boundaries between
// objects, and depth discontinuities (an occluding fold of the surface in front of another part).
#pragma once

#include <cstdint>

#include "core/image.h"

namespace relievo {

struct SilhouetteParams {
  float depth_discontinuity = 0.05f;  ///< relative view-depth jump |d_a - d_b| / min(d_a, d_b) between
                                      ///< 4-neighbours that counts as a contour
};

/// 1 on every covered pixel that has a 4-neighbour (or the canvas border) that is background, belongs to
/// another object, or lies farther away by more than the relative depth threshold; 0 elsewhere. Only the
/// nearer pixel of a depth jump is marked (the occluding side), both pixels of an object boundary at equal
/// depth.
/// @param object_id  W×H object index per pixel, negative = background
/// @param depth      W×H view depth (camera units), ignored on background
Image<uint8_t> silhouette_pixels(const Image<int32_t>& object_id, const Image<float>& depth,
                                 const SilhouetteParams& params = {});
/// The same into `result`, reusing its storage.
void silhouette_pixels(const Image<int32_t>& object_id, const Image<float>& depth, const SilhouetteParams& params,
                       Image<uint8_t>* result);

}  // namespace relievo
