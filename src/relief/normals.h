// vertex_normals: angle-weighted vertex normals (each face normal weighted by the corner angle).
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

/// Unit angle-weighted normals of a triangle mesh; vertices with no non-degenerate face get (0, 0, 1).
/// @param positions  #V
/// @param triangles  #F, counter-clockwise seen from outside (+z for stroke meshes)
std::vector<glm::vec3> vertex_normals(std::span<const glm::vec3> positions,
                                      std::span<const glm::uvec3> triangles);

}  // namespace relievo
