// vertex_normals: angle-weighted vertex normals of a triangle mesh (Thürmer & Wüthrich 1998).
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace relievo {

/// Unit normal per vertex: the sum of the normals of its incident triangles, each weighted by the
/// triangle's interior angle at the vertex, normalised. Triangles are counter-clockwise seen from outside.
/// @param positions  #V positions
/// @param triangles  #F vertex indices, each < #V (precondition)
/// @return #V unit normals; a vertex without (non-degenerate) incident triangles gets (0, 0, 1).
std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::uvec3>& triangles);

}  // namespace relievo
