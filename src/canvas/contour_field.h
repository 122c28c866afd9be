// contour_field: directions derived from a distance field: its unit gradient (central differences) and
// the contour tangent (the gradient turned a quarter turn), which the strokes follow.
#pragma once

#include <glm/glm.hpp>

#include "core/image.h"

namespace relievo {

/// Unit gradient of a scalar field by central differences (one-sided at the border), pixel space
/// (x right, y down). Zero where the difference vector is shorter than `min_length` (flat spots, ridges of
/// the distance field) or a neighbour value is not finite.
Image<glm::vec2> unit_gradient(const Image<float>& field, float min_length = 1e-3f);
/// The same into `result`, reusing its storage.
void unit_gradient(const Image<float>& field, Image<glm::vec2>* result, float min_length = 1e-3f);

/// The gradient turned 90°: t = (-g.y, g.x) for every pixel (zero stays zero). For a distance field this
/// runs along its level sets, i.e. parallel to the nearest contour.
Image<glm::vec2> contour_tangent(const Image<glm::vec2>& gradient);
/// The same into `result`, reusing its storage.
void contour_tangent(const Image<glm::vec2>& gradient, Image<glm::vec2>* result);

}  // namespace relievo
