// vertex_normals, fast_vertex_normals: angle-weighted vertex normals of a triangle mesh (Thürmer & Wüthrich
// 1998) — in double precision for loaded models, and in single precision, four triangles at a time, for
// the many small stroke meshes. The two round differently, so each caller keeps the one its outputs were
// made with.
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

/// Unit normal per vertex: the sum of the normals of its incident triangles, each weighted by the
/// triangle's interior angle at the vertex, normalised. Triangles are counter-clockwise seen from outside.
/// @param positions  #V positions
/// @param triangles  #F vertex indices, each < #V (precondition)
/// @return #V unit normals; a vertex without (non-degenerate) incident triangles gets (0, 0, 1).
std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::uvec3>& triangles);

/// The normals of vertex_normals in single precision: per corner angle a polynomial atan2 (within 1e-5
/// rad) and the third angle as π minus the other two, sums in float. Within 1e-4 in direction of
/// vertex_normals (tests/mesh/normals_test.cpp); a vertex without non-degenerate triangles gets (0, 0, 1).
/// @param positions  #V
/// @param triangles  #F, counter-clockwise seen from outside (+z for stroke meshes), each index < #V
std::vector<glm::vec3> fast_vertex_normals(std::span<const glm::vec3> positions,
                                           std::span<const glm::uvec3> triangles);

}  // namespace relievo
