// orient: the orientation predicate of three points in the plane, the one the polygon, triangulation and
// edge-swap code all test turns with.
#pragma once

#include <glm/glm.hpp>

namespace relievo {

/// Twice the signed area of the triangle (a, b, c): > 0 when a → b → c turns counter-clockwise (x right,
/// y up), < 0 clockwise, 0 when the three are collinear. Plain double arithmetic, no error bound: callers
/// compare it with a tolerance scaled to their coordinates where rounding matters.
inline double orient(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace relievo
