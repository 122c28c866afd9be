// FlatMesh: a planar triangulation of a polygon with holes (the constrained Delaunay triangulation of its
// outline, §2.3.2), plain data with no CGAL types.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace relievo {

struct FlatMesh {
  std::vector<glm::vec2> vertices;  ///< #V, exactly the polygon's points, same order and indices
  std::vector<uint32_t>
      loop_starts;  ///< the polygon's loops (copied): loop i = [loop_starts[i], loop_starts[i+1])
  std::vector<glm::uvec3> triangles;  ///< #F, counter-clockwise (x right, y up)
  /// #F: neighbors[f][k] is the triangle across edge k = (triangles[f][k], triangles[f][(k+1)%3]), or -1 when
  /// that edge is on the outline (a constraint).
  std::vector<glm::ivec3> neighbors;

  bool is_boundary_edge(size_t f, int k) const { return neighbors[f][k] < 0; }
  /// Number of outline edges of triangle f: 2 = terminal (T), 1 = sleeve (S), 0 = junction (J), 3 = the
  /// whole polygon is one triangle.
  int boundary_edge_count(size_t f) const {
    return int(neighbors[f][0] < 0) + int(neighbors[f][1] < 0) + int(neighbors[f][2] < 0);
  }
};

}  // namespace relievo
