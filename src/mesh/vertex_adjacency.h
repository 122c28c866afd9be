// vertex_adjacency: the one-ring of every vertex, over vertices welded by position.
// Many models repeat a vertex along seams (the Utah teapot's patch borders, UV or normal seams); welding
// copies at the same position lets smoothing and curvature see across such seams.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace relievo {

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
