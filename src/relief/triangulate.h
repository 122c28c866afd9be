// triangulate: the constrained Delaunay triangulation of a polygon with holes, boundary vertices only
// (no Steiner points — the chordal axis needs the outline-only triangulation), faces inside the polygon
// kept by a nesting-level flood fill (CGAL 5.5 has no function for it).
#pragma once

#include <string>

#include "relief/flat_mesh.h"
#include "relief/polygon.h"

namespace relievo {

struct TriangulateResult {
  FlatMesh mesh;        ///< empty triangles when it failed
  std::string failure;  ///< empty on success; else kSkipTriangulation's detail
  bool ok() const { return failure.empty(); }
};

/// Skip reason (report key) when a polygon cannot be triangulated.
inline constexpr const char* kSkipTriangulation = "triangulation_failed";

/// Triangulates a polygon (loop 0 outer, the rest holes; orientation free) with CGAL's
/// Constrained_Delaunay_triangulation_2 and exact predicates. Fails (no throw) when constraints intersect,
/// points coincide, a loop has fewer than three points, or a polygon vertex ends up in no inside triangle.
/// The result's vertices are the polygon's points, in order; every outline edge is a triangle edge.
TriangulateResult triangulate(const Polygon& polygon);

}  // namespace relievo
