// enhanced_frame_buffer: the per-pixel samples of line-art rendering (Rössl & Kobbelt §3–§4,
// papers/line-art-rendering-3d-models.txt): the canvas G-buffer (shade, normal, depth, object id,
// silhouettes) plus the projected maximum and minimum principal directions, the principal curvature
// magnitudes and n·v, interpolated barycentrically from the vertices by the canvas rasterizer.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "core/image.h"
#include "mesh/curvature.h"
#include "mesh/mesh.h"

namespace relievo {

struct EnhancedFrameBuffer {
  int width = 0, height = 0;
  Image<float> shade;              ///< grey tone of the canvas light in [0, 1] (0 = black)
  Image<glm::vec3> normal;         ///< unit view-space normal (zero on background)
  Image<float> depth;              ///< view depth, +inf on background
  Image<int32_t> object_id;        ///< kBackground where nothing is drawn
  Image<uint8_t> silhouette;       ///< the canvas's silhouette pixels (coverage, objects, depth jumps)
  Image<float> facing;             ///< n·v of the interpolated normal and the eye ray (−1 on background)
  Image<glm::vec2> max_direction;  ///< unit projected direction of maximum curvature (sign-free)
  Image<glm::vec2> min_direction;  ///< unit projected direction of minimum curvature (sign-free)
  Image<float> max_curvature;      ///< |κ1|, 1 / model units
  Image<float> min_curvature;      ///< |κ2|, 1 / model units

  bool covered(int x, int y) const { return object_id(x, y) != kBackground; }
};

/// The model's vertex curvature on a copy smoothed by `iterations` umbrella steps (λ = 0.5, positions
/// only; 0 = the model itself), as the paper's control of geometric detail (§3).
PrincipalCurvatures smoothed_curvatures(const Mesh& model, int iterations);

/// Renders the direction and curvature layers of `model` through `camera` (back faces culled, as the
/// canvas) and takes the other layers from `canvas` (rendered from the same camera).
/// @param curvatures  per-vertex fields of the model (#V each)
/// @throws InputError when the sizes disagree.
EnhancedFrameBuffer enhanced_frame_buffer(const Mesh& model, const Canvas& canvas, const Camera& camera,
                                          const PrincipalCurvatures& curvatures);

}  // namespace relievo
