// brush_texture: the procedural bristle texture planar strokes are drawn with. u runs along the stroke,
// v across it. rgb: tone of each bristle (multiplies the stroke colour), alpha: coverage, fading out at the
// stroke's tip and tail and at its sides. Deterministic for a seed.
#pragma once

#include <cstdint>

#include "core/image.h"
#include "core/png.h"

namespace relievo::view {

/// @param width, height  texels along and across the stroke, >= 2
Image<Rgba8> brush_texture(int width = 128, int height = 32, uint64_t seed = 7);

}  // namespace relievo::view
