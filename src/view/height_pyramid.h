// height_pyramid: the conservative maximum mip chain the shadow pass skips empty space with
// (shaders/relief_shadow.frag). Level 0 is the map padded to power-of-two sides P × Q (so every level
// halves exactly, as OpenGL mip chains must): texel (i, j) of the map holds the largest height within its
// 3×3 neighbourhood (every texel a bilinear sample whose floor is (i, j) can read; borders clamped), the
// padding 0. Level L + 1 holds the maximum of its 2×2 children in level L, down to 1×1; so level L, texel
// (i >> L, j >> L) bounds every bilinear sample that falls in map texel (i, j).
#pragma once

#include <vector>

#include "core/image.h"

namespace relievo::view {

/// @param height  W×H heights ≥ 0, not empty
/// @return levels 0 … log2 max(P, Q), level L of size max(1, P >> L) × max(1, Q >> L)
/// @throws InputError for an empty map
std::vector<Image<float>> height_pyramid(const Image<float>& height);

}  // namespace relievo::view
