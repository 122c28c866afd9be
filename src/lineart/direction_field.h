// Direction fields of line art (§5): sign-free 2-D directions per pixel, low-pass filtered on the
// doubled-angle tensor (d ↦ (cos 2θ, sin 2θ), where d and −d agree), and sampled along streamlines.
#pragma once

#include <glm/glm.hpp>

#include "core/image.h"

namespace relievo {

/// Gaussian filter (three box passes per axis) of a sign-free unit direction field: the doubled-angle
/// vectors, weighted by `weight` (e.g. the curvature anisotropy), are blurred with standard deviation `sigma`
/// pixels over the pixels `mask` covers (not kBackground; normalised convolution: background pixels give
/// nothing), and the result halved back into unit directions. Pixels outside the mask, or where nothing with
/// weight is near, get zero.
/// @param coherence  optional W×H output: length of the blurred tensor over the blurred weight in
///                   [0, 1] (1 = all directions agree)
Image<glm::vec2> filter_directions(const Image<glm::vec2>& directions, const Image<float>& weight,
                                   const Image<int32_t>& mask, float sigma,
                                   Image<float>* coherence = nullptr);

/// The field at a continuous pixel position (nearest pixel; zero outside the image), turned to agree
/// with `previous` (dot >= 0).
glm::vec2 direction_at(const Image<glm::vec2>& field, glm::vec2 p, glm::vec2 previous);

/// A Gaussian blur approximated by three box passes per axis, of a scalar image (renormalised at the
/// borders), standard deviation sigma pixels; core/blur.h has the exact kernel.
Image<float> box_gaussian_blur(const Image<float>& image, float sigma);

}  // namespace relievo
