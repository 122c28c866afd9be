// vertex_corners: the triangle corners at every vertex, in compressed rows.
// vertex_adjacency: the one-ring of every vertex, over vertices welded by position.
// Many models repeat a vertex along seams (the Utah teapot's patch borders, UV or normal seams); welding
// copies at the same position lets smoothing and curvature see across such seams.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

/// The corners at each vertex. Corner c = 3·f + k is corner k of triangle f (triangles[f][k]).
struct VertexCorners {
  std::vector<uint32_t> start;    ///< #V + 1; the corners at vertex v are corners[start[v], start[v+1])
  std::vector<uint32_t> corners;  ///< 3·#F corner indices, each vertex's in increasing order

  size_t count(uint32_t v) const { return start[v + 1] - start[v]; }
};

/// Groups the corners of a triangle list by vertex (a counting sort, linear time). A triangle that
/// repeats a vertex lists it once per corner.
/// @param vertex_count  #V
/// @param triangles     #F vertex indices, each < #V (precondition)
VertexCorners vertex_corners(size_t vertex_count, std::span<const glm::uvec3> triangles);

/// Welded vertex groups and their one-rings in compressed-row form.
struct VertexAdjacency {
  std::vector<uint32_t> group;  ///< #V group of each vertex (vertices at bit-identical positions share one)
  std::vector<uint32_t> representative;  ///< #G the first vertex of each group
  std::vector<uint32_t>
      offsets;  ///< #G + 1; the neighbours of group g are neighbors[offsets[g], offsets[g+1])
  std::vector<uint32_t> neighbors;  ///< neighbouring groups (joined by a triangle edge), sorted, no repeats

  size_t group_count() const { return representative.size(); }
  size_t degree(uint32_t g) const { return offsets[g + 1] - offsets[g]; }
  const uint32_t* begin(uint32_t g) const { return neighbors.data() + offsets[g]; }
  const uint32_t* end(uint32_t g) const { return neighbors.data() + offsets[g + 1]; }
};

/// @param positions  #V positions
/// @param triangles  #F vertex indices, each < #V (precondition)
VertexAdjacency vertex_adjacency(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::uvec3>& triangles);

}  // namespace relievo
