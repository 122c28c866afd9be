// spine: Teddy's chordal axis on the outline-only constrained Delaunay triangulation (Igarashi et al.
// 1999; volumetric-strokes.txt §2.3.2, Tables 1–2, Fig. 6–7). Triangles are classified T (two outline
// edges), S (one) or J (none); the chordal axis joins the midpoints of interior edges (S) and a J's
// centroid to its edge midpoints; insignificant branches are pruned from the T triangles by the semicircle
// test and their region fanned; the triangles the spine crosses are subdivided so that every triangle
// joins spine and boundary vertices; constrained edge swaps then improve the triangles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "relief/flat_mesh.h"

namespace relievo {

struct SpineParams {
  bool prune = true;           ///< prune insignificant branches from T triangles (Teddy's semicircle test)
  float disc_slack = 1e-4f;    ///< a vertex passes the semicircle test within (1 + slack) × the radius
  float min_fan_sine = 1e-3f;  ///< a fan is accepted only if each of its triangles has sin(angle at the
                               ///< centre) above this; else the region retreats (see SpineReport)
  bool edge_swaps = true;      ///< improve with constrained edge swaps (Delaunay criterion, after Lee et al.)
  int max_swaps_per_triangle = 4;  ///< bound on the swaps: this × the triangle count
};

struct SpineReport {
  size_t terminal = 0, sleeve = 0, junction = 0;  ///< classification of the input triangles (Table 1)
  size_t single = 0;           ///< input triangles with three outline edges (the polygon is one triangle)
  size_t pruned_branches = 0;  ///< T regions fanned from the midpoint of their last interior edge
  size_t junction_fans = 0;    ///< branches fanned together with the J triangle they reached
  size_t blob_fans = 0;        ///< whole polygons fanned from one interior point (no spine line)
  size_t fan_retreats = 0;     ///< fans given up for a smaller region because the region was not
                               ///< star-shaped from the fan centre
  size_t swaps = 0;            ///< edge swaps done
  size_t junction_like = 0;    ///< output triangles with neither an outline nor a spine edge (Lee's J
                               ///< triangles after reclassification), after the swaps
  size_t unjoined = 0;         ///< output triangles lacking a spine or a boundary vertex (0 expected)
};

/// The flat, subdivided mesh with its spine.
struct SpineMesh {
  std::vector<glm::vec2>
      vertices;  ///< outline vertices first (the FlatMesh's, same indices), then spine vertices
  uint32_t boundary_count = 0;        ///< vertices [0, boundary_count) lie on the outline
  std::vector<uint32_t> loop_starts;  ///< the outline loops over [0, boundary_count), as in the Polygon
  std::vector<glm::uvec3> triangles;  ///< counter-clockwise
  /// #F·3 half-edge twins: opposite[3f + k] is the half-edge 3g + k' running the other way along edge k
  /// (triangles[f][k] → triangles[f][(k+1)%3]) of triangle f, or -1 on the outline.
  std::vector<int32_t> opposite;
  std::vector<glm::uvec2> spine_edges;  ///< the spine graph (both ends spine vertices)
  SpineReport report;

  bool is_spine(uint32_t v) const { return v >= boundary_count; }
};

/// Builds the spine mesh of a triangulated polygon. Degenerate inputs are handled: a single triangle (fanned
/// from its centroid), no J triangle (one sleeve chain, pruned from both ends), convex blobs (fanned from one
/// point when the semicircle test swallows everything), thin slivers.
/// @param flat  a valid triangulation (triangulate's output)
SpineMesh spine(const FlatMesh& flat, const SpineParams& params = {});

}  // namespace relievo
