// ChartGraph: a set of triangles with the edges a chart may grow across, the plain-C++ half of the
// parameterisation (no CGAL here). Vertices are welded by bit-identical position, so copies of a vertex
// along a file's normal or uv seams join; an edge joins two faces when exactly two faces share it, they run
// it in opposite directions (consistent orientation), they belong to the same object and their dihedral
// angle stays below the feature angle. Every other edge is a chart boundary, so non-manifold edges and
// vertices never lie inside a chart (see grow_charts).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace relievo::parameterize_detail {

struct ChartGraph {
  std::vector<uint32_t> faces;                    ///< #f mesh face index of each local face
  std::vector<glm::uvec3> triangles;              ///< #f local vertex indices (< positions.size())
  std::vector<std::array<int32_t, 3>> neighbors;  ///< #f local face across edge k (corners k, k+1), or −1
  std::vector<glm::dvec3> normals;                ///< #f unit face normals
  std::vector<double> areas;                      ///< #f 3D areas (model units²)
  std::vector<glm::dvec3> positions;              ///< local vertex positions

  size_t face_count() const { return faces.size(); }
};

/// Whether a triangle has no area to parameterise: it repeats a welded vertex or its cross product is
/// below 1e-10 of its longest edge squared (collinear corners).
bool degenerate_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

/// The graph of the mesh's non-degenerate faces (mesh order). `degenerate` receives the others.
/// @param feature_angle  degrees; edges with a larger dihedral angle are not crossed
ChartGraph mesh_chart_graph(const Mesh& mesh, double feature_angle, std::vector<uint32_t>* degenerate);

/// The subgraph of `graph` on the local faces `subset` (each < graph.face_count(), no repeats), in that
/// order, with its vertices renumbered in order of first use; adjacency to faces outside is dropped.
ChartGraph subgraph(const ChartGraph& graph, std::span<const uint32_t> subset);

/// subgraph for each of a partition's parts in one pass (linear in the graph's size).
std::vector<ChartGraph> subgraphs(const ChartGraph& graph, const std::vector<std::vector<uint32_t>>& parts);

}  // namespace relievo::parameterize_detail
