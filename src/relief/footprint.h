// Footprint: the area one stroke covers on the canvas — a capsule (stadium) or an ellipse of
// length_px × width_px along the stroke's centre line, which may be curved — with its colour, in canvas
// pixels (y down) or, after footprint_in_relief, in relief space.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "strokes/stroke.h"

namespace relievo {

enum class FootprintShape {
  capsule,  ///< the centre line (length L − W) swept by a disc of diameter W (exact signed distance)
  ellipse,  ///< semi-axes L/2 and W/2 about the centre line (signed distance approximated)
};

struct Footprint {
  glm::vec2 center{0.0f};           ///< pixels; the midpoint (by arc length) of the centre line
  glm::vec2 direction{1.0f, 0.0f};  ///< unit long axis (the centre line's chord)
  float half_length = 0.5f;         ///< pixels, ≥ half_width: half the centre line's arc plus half_width
  float half_width = 0.5f;          ///< pixels, > 0
  glm::vec3 color{0.0f};            ///< linear RGB
  uint32_t key = 0;                 ///< the stroke's random key
  uint8_t path_points = 0;          ///< ≥ 2: the centre line is `path`; 0: the straight segment through
                                    ///< center along direction, of length 2 (half_length − half_width)
  std::array<glm::vec2, kStrokePathPoints> path{};  ///< start to end
};

/// The footprint of a stroke; widths below min_width_px are raised to it, lengths below the width too.
/// Returns false (and leaves `out` alone) when the stroke has non-finite fields or no size.
bool stroke_footprint(const Stroke& stroke, float min_width_px, Footprint* out);

/// Signed distance in pixels from p to the footprint's outline: negative inside.
float footprint_distance(const Footprint& footprint, glm::vec2 p, FootprintShape shape);

/// Where p lies in a footprint's own frame.
struct FootprintFrame {
  float along = 0.0f;   ///< arc length from the stroke's start to p's nearest centre-line point, in
                        ///< [0, 2·(half_length − half_width)]; beyond the ends it keeps going (< 0, > length)
  float across = 0.0f;  ///< signed distance from the centre line (positive to the left of the heading)
  float length = 0.0f;  ///< the centre line's arc length
  glm::vec2 tangent{1.0f, 0.0f};  ///< unit heading of the centre line at the nearest point
};

/// p in the footprint's frame (see FootprintFrame).
FootprintFrame footprint_frame(const Footprint& footprint, glm::vec2 p);

/// The squared distance from p to segment k (path[k] to path[k + 1], k + 1 < path_points) of a curved
/// footprint's centre line. A curved capsule's distance is sqrt of the least over its segments, minus
/// half_width.
float centre_segment_distance2(const Footprint& footprint, int k, glm::vec2 p);

/// A lower bound of footprint_distance(footprint, p, shape), from the centre alone (cheap).
float footprint_distance_bound(const Footprint& footprint, glm::vec2 p, FootprintShape shape);

/// An axis-aligned box, pixels (or relief units, like the footprint it bounds).
struct BoundingBox {
  glm::vec2 lo{0.0f}, hi{0.0f};
};

/// A box holding the footprint's whole area (signed distance ≤ 0) for `shape`.
BoundingBox footprint_bounds(const Footprint& footprint, FootprintShape shape);

/// The index of the footprint "under" p: the one p lies deepest inside, else the nearest (smallest
/// signed distance; ties go to the lower index). footprints must not be empty.
size_t footprint_under(std::span<const Footprint> footprints, glm::vec2 p, FootprintShape shape);

}  // namespace relievo
