// layer_images: viewable 8- and 16-bit images of the Canvas layers (what `relievo canvas` writes).
#pragma once

#include <cstdint>

#include "canvas/canvas.h"
#include "core/image.h"
#include "core/png.h"

namespace relievo {

/// Linear RGB in [0, 1] → sRGB-encoded 8-bit (IEC 61966-2-1 transfer curve), for display: each channel
/// clamped to [0, 1] (NaN as 0), rounded to the nearest multiple of 1/4096, then encoded and rounded.
Image<Rgb8> srgb_image(const Image<glm::vec3>& linear);

/// View-space normals as 0.5 + 0.5 n per channel; background black.
Image<Rgb8> normal_image(const Canvas& canvas);

/// View depth as 16-bit grey, nearest covered pixel 65535, farthest 1, background 0.
/// @param[out] nearest, farthest  the depth range mapped (camera units), to decode the image
Image<uint16_t> depth_image(const Canvas& canvas, float* nearest, float* farthest);

/// Detail (red channel) as 8-bit grey; background 0.
Image<uint8_t> detail_image(const Canvas& canvas);

/// Silhouette distance as 8-bit grey, 0 on silhouettes rising to 255 at `scale` pixels (clamped), where
/// scale is the largest distance over covered pixels.
/// @param[out] scale  pixels mapped to 255
Image<uint8_t> distance_image(const Canvas& canvas, float* scale);

/// Contour tangents on covered pixels as (0.5 + 0.5 t.x, 0.5 + 0.5 t.y, 0.5); black on background and where
/// the tangent is undefined.
Image<Rgb8> tangent_image(const Canvas& canvas);

}  // namespace relievo
