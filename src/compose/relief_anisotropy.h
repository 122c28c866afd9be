// relief_anisotropy: how strongly a relief's fine texture runs along its strokes — the measure of brush
// marks. The fine relief is the height minus its Gaussian blur; its gradient is split into the part
// across the local stroke direction and the part along it. Bristle ridges that run along the strokes
// give much more energy across than along; a smooth dome with ragged edges gives about as much of each.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>

#include "core/image.h"

namespace relievo {

struct ReliefAnisotropy {
  double across = 0.0;  ///< mean squared fine-relief slope across the stroke direction (height units² / px²)
  double along = 0.0;   ///< the same along the stroke direction
  size_t pixels = 0;    ///< pixels measured
  double ratio() const { return along > 0.0 ? across / along : 0.0; }
};

/// Measures over the pixels that are painted, have a direction, and whose 3×3 neighbourhood is painted.
/// @param height     the height field (any units)
/// @param direction  unit stroke direction per pixel, image axes (x right, rows down); zero = none
/// @param painted    1 where paint is
/// @param sigma_px   the blur that separates the fine relief from the form, pixels (> 0)
/// @throws InputError when the images differ in size or sigma_px is not positive.
ReliefAnisotropy relief_anisotropy(const Image<float>& height, const Image<glm::vec2>& direction,
                                   const Image<uint8_t>& painted, float sigma_px = 1.5f);

}  // namespace relievo
