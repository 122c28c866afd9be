// creases: the C¹ discontinuities of a mesh (edges whose dihedral angle exceeds a threshold), chained into
// polylines over vertices welded by position, projected into the canvas and kept where they are visible.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "mesh/mesh.h"

namespace relievo {

/// A chain of crease edges in model space.
struct CreaseLine {
  std::vector<glm::vec3> points;  ///< model-space vertices, consecutive ones joined by a crease edge
  uint32_t object = 0;            ///< the object of its faces
};

/// The edges whose two faces' normals are more than `crease_degrees` apart (edges of more than two faces
/// count as creases; boundary edges do not), chained through vertices where exactly two meet.
/// Deterministic order. Zero-area faces are ignored.
std::vector<CreaseLine> crease_lines(const Mesh& mesh, float crease_degrees);

/// A visible piece of a crease in canvas pixels, sampled at most `spacing` pixels apart.
struct CreaseTrace {
  std::vector<glm::vec2> points;
};

/// The visible pieces of the crease lines: a sample is visible when it projects inside the canvas in
/// front of the camera, the range of canvas depths of its object's pixels in the 3×3 block around it
/// meets [d (1 - tolerance), d (1 + tolerance)] (d its own depth), and `blocked` (when given, W×H) is 0
/// at its pixel.
std::vector<CreaseTrace> visible_creases(const std::vector<CreaseLine>& lines, const Canvas& canvas,
                                         const Camera& camera, float tolerance, float spacing,
                                         const Image<uint8_t>* blocked);

}  // namespace relievo
