// normal_map: the canvas normals bent by the materials' tangent-space normal maps (glTF normalTexture),
// so the canvas light — and every family reading the shade — sees the surface detail the map carries.
// Each visible pixel of a face whose material has a usable normal map reads the map at the pixel's
// perspective-correct texture coordinates (filtered over its footprint, as the base colour is), and its
// normal becomes T·n.x + U·n.y + N·n.z: N the interpolated normal, T the face's direction of increasing
// u and U of decreasing v (the image's up, glTF's convention), both made orthonormal to N per pixel
// (per-face tangents from the positions and texture coordinates, not the file's TANGENT attribute).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "core/image.h"
#include "mesh/mesh.h"

namespace relievo {

/// True when some material of the mesh has a normal map whose texture and texture-coordinate set exist.
bool has_normal_maps(const Mesh& mesh);

/// Bends `normal` (unit view-space normals, the canvas layer) at every pixel whose face (face_id, -1 =
/// none) has a normal-mapped material. Faces without usable texture coordinates (zero uv area) or seen
/// edge-on keep their normals.
/// @param view  the camera's view matrix (model → view space)
/// @param clip  #V clip-space vertex positions of the render
void apply_normal_maps(const Mesh& mesh, const glm::mat4& view, const std::vector<glm::vec4>& clip,
                       const Image<int32_t>& face_id, Image<glm::vec3>* normal);

}  // namespace relievo
