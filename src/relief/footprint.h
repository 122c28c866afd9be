// Footprint: the area one stroke covers on the canvas — a capsule (stadium) or an ellipse of
// length_px × width_px along the stroke direction — with its colour, in canvas pixels (y down).
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "strokes/stroke.h"

namespace relievo {

enum class FootprintShape {
  capsule,  ///< a segment of length L − W swept by a disc of diameter W (exact signed distance)
  ellipse,  ///< semi-axes L/2 and W/2 (signed distance approximated by scaling the radial error)
};

struct Footprint {
  glm::vec2 center{0.0f};           ///< pixels
  glm::vec2 direction{1.0f, 0.0f};  ///< unit long axis
  float half_length = 0.5f;         ///< pixels, ≥ half_width
  float half_width = 0.5f;          ///< pixels, > 0
  glm::vec3 color{0.0f};            ///< linear RGB
};

/// The footprint of a stroke; widths below min_width_px are raised to it, lengths below the width too.
/// Returns false (and leaves `out` alone) when the stroke has non-finite fields or no size.
bool stroke_footprint(const Stroke& stroke, float min_width_px, Footprint* out);

/// Signed distance in pixels from p to the footprint's outline: negative inside.
float footprint_distance(const Footprint& footprint, glm::vec2 p, FootprintShape shape);

/// The index of the footprint "under" p: the one p lies deepest inside, else the nearest (smallest
/// signed distance; ties go to the lower index). footprints must not be empty.
size_t footprint_under(std::span<const Footprint> footprints, glm::vec2 p, FootprintShape shape);

}  // namespace relievo
