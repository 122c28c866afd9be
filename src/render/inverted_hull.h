// inverted_hull: the outline geometry of adaptive-stylization-vertex-attributes.txt §3 — the model with
// every vertex pushed out along its outline normal by lerp(t_min, t_max, red) (render/shading.h, formula
// 3), with flipped winding, so that drawn single-sided it shows only its inside: a band around the model
// in any renderer (the CPU outline render, the exported outline.glb).
#pragma once

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace relievo {

struct HullParams {
  float t_min = 0.002f;         ///< extrusion at red = 0, fraction of the bounding-sphere radius, ≥ 0
  float t_max = 0.015f;         ///< extrusion at red = 1, fraction of the bounding-sphere radius, ≥ 0
  bool constant_width = false;  ///< multiply by |eye − vertex| / |eye − target| (needs an eye)
};

/// The extruded, winding-flipped hull. Positions moved along outline_normals(mesh); normals the negated
/// outline normals (consistent with the flipped winding); colours copied; face objects copied.
/// @param eye, target  camera position and look-at point (model space), used when constant_width
/// @throws InputError for an empty mesh, out-of-range indices or negative t.
Mesh inverted_hull(const Mesh& mesh, const HullParams& params = {}, glm::vec3 eye = glm::vec3(0.0f),
                   glm::vec3 target = glm::vec3(0.0f));

}  // namespace relievo
