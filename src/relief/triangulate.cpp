// The only translation unit of Relievo that includes CGAL.
#include "relief/triangulate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <exception>
#include <utility>
#include <vector>

namespace relievo {

namespace {

struct FaceInfo {
  int nesting = -1;  ///< constraints crossed from the infinite face; odd = inside the polygon
  int index = -1;    ///< index in the output, inside faces only
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, Kernel>;
using FaceBaseInfo = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceBaseInfo>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Any intersection between constraints (even at a point) throws: the outline must be simple.
using Cdt =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, DataStructure, CGAL::No_constraint_intersection_tag>;
using Point = Cdt::Point;
using FaceHandle = Cdt::Face_handle;

// Breadth-first flood fill of the faces reachable from `start` without crossing a constraint; constrained
// edges met on the way are queued to seed the next nesting level.
void fill_level(Cdt& cdt, FaceHandle start, int level, std::vector<Cdt::Edge>* crossings) {
  if (start->info().nesting != -1) return;
  std::vector<FaceHandle> queue{start};
  start->info().nesting = level;
  while (!queue.empty()) {
    const FaceHandle face = queue.back();
    queue.pop_back();
    for (int i = 0; i < 3; ++i) {
      const FaceHandle next = face->neighbor(i);
      if (next->info().nesting != -1) continue;
      if (cdt.is_constrained(Cdt::Edge(face, i))) {
        crossings->push_back(Cdt::Edge(face, i));
      } else {
        next->info().nesting = level;
        queue.push_back(next);
      }
    }
  }
}

TriangulateResult fail(std::string why) {
  TriangulateResult r;
  r.failure = std::move(why);
  return r;
}

}  // namespace

TriangulateResult triangulate(const Polygon& polygon) {
  const size_t n = polygon.points.size();
  if (polygon.loop_count() == 0) return fail("no loops");
  for (size_t l = 0; l < polygon.loop_count(); ++l)
    if (polygon.loop(l).size() < 3) return fail("a loop has fewer than three points");
  for (const glm::vec2& p : polygon.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return fail("non-finite point");

  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles(n);
  try {
    std::vector<std::pair<Point, uint32_t>> points;
    points.reserve(n);
    for (uint32_t i = 0; i < n; ++i) points.emplace_back(Point(polygon.points[i].x, polygon.points[i].y), i);
    cdt.insert(points.begin(), points.end());  // spatially sorted insertion
    if (cdt.number_of_vertices() != n) return fail("coincident points");
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) handles[v->info()] = v;
    for (uint32_t i = 0; i < n; ++i) cdt.insert_constraint(handles[i], handles[polygon.next(i)]);
  } catch (const std::exception&) {
    // CGAL reports intersecting constraints (and failed preconditions) as exceptions.
    return fail("constraints intersect");
  }
  if (cdt.number_of_vertices() != n) return fail("constraints intersect");

  std::vector<Cdt::Edge> crossings;
  fill_level(cdt, cdt.infinite_face(), 0, &crossings);
  while (!crossings.empty()) {
    const Cdt::Edge e = crossings.back();
    crossings.pop_back();
    const FaceHandle other = e.first->neighbor(e.second);
    if (other->info().nesting == -1) fill_level(cdt, other, e.first->info().nesting + 1, &crossings);
  }

  TriangulateResult result;
  FlatMesh& mesh = result.mesh;
  mesh.vertices = polygon.points;
  mesh.loop_starts = polygon.loop_starts;
  std::vector<FaceHandle> inside;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    f->info().index = int(inside.size());
    inside.push_back(f);
  }
  // A polygon of n points and h holes triangulates into exactly n + 2h − 2 triangles.
  const size_t holes = polygon.loop_count() - 1;
  if (inside.size() != n + 2 * holes - 2)
    return fail("unexpected triangle count (loops not nested properly)");
  mesh.triangles.reserve(inside.size());
  mesh.neighbors.reserve(inside.size());
  std::vector<uint8_t> used(n, 0);
  for (const FaceHandle& f : inside) {
    glm::uvec3 t;
    glm::ivec3 across;
    for (int k = 0; k < 3; ++k) {
      t[k] = f->vertex(k)->info();
      used[t[k]] = 1;
      // Edge k joins vertices k and k+1: CGAL indexes it by the opposite vertex, k+2.
      const int opposite = (k + 2) % 3;
      const FaceHandle other = f->neighbor(opposite);
      across[k] =
          cdt.is_constrained(Cdt::Edge(f, opposite)) || other->info().index < 0 ? -1 : other->info().index;
    }
    mesh.triangles.push_back(t);
    mesh.neighbors.push_back(across);
  }
  for (uint8_t u : used)
    if (!u) return fail("a polygon vertex lies in no inside triangle");
  return result;
}

}  // namespace relievo
