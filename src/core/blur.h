// gaussian_blur: the exact separable Gaussian blur of a scalar image (the fine relief of compose, the edge
// map of the sketch snake).
#pragma once

#include "core/image.h"

namespace relievo {

/// A separable Gaussian blur of the field: σ in pixels (> 0), a kernel of radius max(1, ⌈3σ⌉) normalised
/// to sum 1, edges clamped (the border pixel repeats).
Image<float> gaussian_blur(const Image<float>& field, float sigma_px);

}  // namespace relievo
