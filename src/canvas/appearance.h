// appearance: the canvas's albedo from the model's materials — each visible pixel's base colour from
// its face's material: the base-colour texture at the pixel's perspective-correct texture coordinates,
// filtered over the pixel's footprint (mip level from the coordinates' screen derivatives), times the
// material's colour factor.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "core/image.h"
#include "mesh/mesh.h"

namespace relievo {

struct AppearanceParams {
  bool textures = true;          ///< sample base-colour textures (false: every material gives its factor)
  bool factors = true;           ///< untextured materials give their factor (false: they keep the albedo)
  unsigned threads = 0;          ///< worker threads over row bands; 0 = the hardware's
};

/// Overwrites `albedo` at every pixel whose face (face_id, -1 = none) has a material, as the params say.
/// Texture coordinates are interpolated from the face's corner coordinates with the perspective-correct
/// weights of the pixel centre, recomputed from the face's clip-space vertices (so the rasterizer only
/// stores face indices); derivatives of those weights give the footprint. Faces whose material reads a
/// texture-coordinate set the mesh lacks, or seen exactly edge-on, get the factor.
/// @param clip   #V clip-space vertex positions of the render (camera.h's projection · view)
/// @param face_id  per-pixel face index into mesh.triangles, the size of albedo
/// @pre mesh.face_materials is empty or has one entry per triangle
void resolve_appearance(const Mesh& mesh, const std::vector<glm::vec4>& clip, const Image<int32_t>& face_id,
                        const AppearanceParams& params, Image<glm::vec3>* albedo);

/// True when the mesh has a material on at least one face (resolve_appearance would change something).
bool has_appearance(const Mesh& mesh);

}  // namespace relievo
