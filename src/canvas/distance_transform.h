// distance_transform: the exact Euclidean distance transform of a binary seed mask (Felzenszwalb &
// Huttenlocher 2012, "Distance transforms of sampled functions"), linear in the number of pixels.
#pragma once

#include <cstdint>
#include <span>

#include "core/image.h"

namespace relievo {

/// Squared Euclidean distance (pixels²) from every pixel centre to the nearest pixel whose seed value is
/// non-zero. Exact (integer-valued). Every pixel is +inf when there is no seed.
/// @param seeds  W×H mask, non-zero = seed
Image<float> squared_distance_transform(const Image<uint8_t>& seeds);

/// Euclidean distance (pixels) to the nearest seed pixel: the square root of squared_distance_transform.
Image<float> distance_transform(const Image<uint8_t>& seeds);

/// The same into `result`, reusing its storage (`squared` selects squared_distance_transform's output).
void distance_transform(const Image<uint8_t>& seeds, Image<float>* result, bool squared = false);

/// The 1-D lower envelope step of Felzenszwalb–Huttenlocher: out[q] = min_p (q - p)² + f[p] over the
/// samples with finite f[p] (+inf when none is finite). `out` has f's size and may not alias it.
void squared_distance_transform_1d(std::span<const float> f, std::span<float> out);

}  // namespace relievo
