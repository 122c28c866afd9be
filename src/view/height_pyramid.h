// The two pyramids of the relief shadow pass (shaders/relief_shadow.frag), which marches render/shading.h
// formula 2b on the GPU: the low-pass levels it reads the occluder heights from, laid out as an OpenGL mip
// chain, and the conservative maxima it skips empty space with.
//
// Low-pass levels (render/shadow_march.h low_pass_pyramid) halve with ⌈w / 2⌉, an OpenGL mip chain with
// ⌊w / 2⌋. low_pass_texture_levels makes both agree: the chain's level 0 is the map grown to P × Q, the
// sides rounded up to multiples of 2^(n − 1) for n levels, so that level ℓ, (P >> ℓ) × (Q >> ℓ), holds
// low-pass level ℓ in its top-left corner and the level's border texels repeated beyond. Then texel (k, m)
// of level ℓ is centred at map texel position ((k + ½)·2^ℓ, (m + ½)·2^ℓ) as on the CPU, and a bilinear,
// clamp-to-edge lookup of level ℓ at uv = t / (P, Q) (t a map texel position) returns the CPU's bilinear,
// border-clamped value of that level at t; a trilinear one at a fractional level λ blends levels ⌊λ⌋ and
// ⌊λ⌋ + 1 linearly, as formula 2b does.
//
// Maxima (height_pyramid): one mip chain per low-pass level ℓ, the layers of one texture array. Over the
// map padded to power-of-two sides P2 × Q2 (so every mip level halves exactly), mip level L ≥ 1 of layer ℓ
// holds at texel (I, J) the largest value any bilinear read of low-pass level ℓ or a coarser one can
// return at a position in the 2^L × 2^L map texels [I·2^L, (I + 1)·2^L) × [J·2^L, (J + 1)·2^L) — for
// cells on the map's edge also everywhere beyond it, where reads clamp — and 0 where the cell holds only
// padding; level L + 1 is the maximum of its 2×2 children in level L, down to 1×1. So texel (i >> L,
// j >> L) of level L of layer ℓ bounds every sample a march reads, from one at low-pass level ℓ on, while
// it stays in map texel (i, j). (A march's level only grows along the ray, so from a sample at level ℓ on,
// the levels read are ℓ and coarser.) The chains start at level 1: the march checks no single texels. With
// one low-pass level (a point light) level 1 is the 4×4 maximum around each 2×2 cell: every texel a
// bilinear sample in it can read.
#pragma once

#include <vector>

#include "core/image.h"

namespace relievo::view {

/// @param low_pass  low_pass_pyramid levels (at least one, level 0 W×H, not empty)
/// @return levels 0 … n − 1, level ℓ of size (P >> ℓ) × (Q >> ℓ), see above
/// @throws InputError for an empty pyramid or map
std::vector<Image<float>> low_pass_texture_levels(const std::vector<Image<float>>& low_pass);

/// @param low_pass  low_pass_pyramid levels of heights ≥ 0 (at least one, level 0 W×H, not empty)
/// @return layers[ℓ] for every low-pass level ℓ, each with mip levels 1 … max(1, log2 max(P2, Q2)) at
///         indices 0, 1, …, level L of size max(1, P2 >> L) × max(1, Q2 >> L), see above
/// @throws InputError for an empty pyramid or map
std::vector<std::vector<Image<float>>> height_pyramid(const std::vector<Image<float>>& low_pass);

}  // namespace relievo::view
