// edge_topology: how the triangles of a mesh meet along their edges and around their vertices — the
// 2-manifold test behind the stroke-mesh checks (relief/mesh_checks.h) and the print solid's
// closedness (export/solid.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

struct EdgeTopology {
  /// An oriented 2-manifold, with or without boundary: no triangle repeats a vertex; every edge lies in
  /// one triangle (a boundary edge) or in two that run it in opposite directions; at most one boundary
  /// edge leaves each vertex; the triangles at each vertex form one fan (its corners are joined through
  /// shared edges); every vertex is used.
  bool manifold = false;
  std::vector<glm::uvec2> edges;  ///< each undirected edge once, ordered by (min, max) index, as (from, to)
                                  ///< of its half-edge in the lowest-numbered triangle
  std::vector<int64_t> boundary_next;  ///< #V: the vertex the boundary edge leaving v goes to, or −1
  size_t boundary_edges = 0;           ///< edges in one triangle only
};

/// @param vertex_count  #V
/// @param triangles     #F vertex indices, each < #V (precondition)
EdgeTopology edge_topology(size_t vertex_count, std::span<const glm::uvec3> triangles);

}  // namespace relievo
