#include "parameterize/lscm_chart.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

namespace relievo::parameterize_detail {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;
namespace SMP = CGAL::Surface_mesh_parameterization;

void set_error(std::string* error, const std::string& reason) {
  if (error) *error = reason;
}

}  // namespace

std::optional<std::vector<glm::dvec2>> lscm_chart(std::span<const glm::dvec3> positions,
                                                  std::span<const glm::uvec3> triangles, std::string* error) {
  SurfaceMesh mesh;
  mesh.reserve(SurfaceMesh::size_type(positions.size()), SurfaceMesh::size_type(3 * triangles.size()),
               SurfaceMesh::size_type(triangles.size()));
  for (const glm::dvec3& p : positions) mesh.add_vertex(Kernel::Point_3(p.x, p.y, p.z));
  for (const glm::uvec3& t : triangles) {
    if (mesh.add_face(VertexIndex(t.x), VertexIndex(t.y), VertexIndex(t.z)) == SurfaceMesh::null_face()) {
      set_error(error, "a triangle does not fit a manifold mesh");
      return std::nullopt;
    }
  }
  SurfaceMesh::Halfedge_index border = SurfaceMesh::null_halfedge();
  for (const SurfaceMesh::Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h)) {
      border = h;
      break;
    }
  if (border == SurfaceMesh::null_halfedge()) {
    set_error(error, "the chart has no boundary");
    return std::nullopt;
  }
  auto [uv_map, created] = mesh.add_property_map<VertexIndex, Kernel::Point_2>("v:uv", Kernel::Point_2(0, 0));
  (void)created;
  SMP::LSCM_parameterizer_3<SurfaceMesh> lscm;
  const SMP::Error_code status = SMP::parameterize(mesh, lscm, border, uv_map);
  if (status != SMP::OK) {
    set_error(error, SMP::get_error_message(status));
    return std::nullopt;
  }
  std::vector<glm::dvec2> uv(positions.size());
  for (const VertexIndex v : mesh.vertices()) uv[v.idx()] = {uv_map[v].x(), uv_map[v].y()};
  return uv;
}

}  // namespace relievo::parameterize_detail
