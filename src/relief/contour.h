// contour_loops: sub-pixel marching squares — the closed iso-lines {f = 0} of a sampled scalar field,
// traced into oriented loops.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace relievo {

/// Traces the boundary between inside (f > 0) and outside (f ≤ 0) of a field sampled at the nodes of a
/// grid: node (i, j) sits at (i, j). Crossings are placed on grid edges by linear interpolation, saddles
/// are resolved by the mean of the four corners. Samples beyond the grid count as outside, so every loop
/// closes. Loops keep the inside on their left in the (x = i, y = j) plane: outer boundaries run
/// counter-clockwise there (positive signed_area2) and holes clockwise. Loops never share points.
std::vector<std::vector<glm::vec2>> contour_loops(const Image<float>& field);

}  // namespace relievo
