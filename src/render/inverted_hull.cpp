#include "render/inverted_hull.h"

#include "core/error.h"
#include "render/outline_normals.h"
#include "render/shading.h"

namespace relievo {

Mesh inverted_hull(const Mesh& mesh, const HullParams& params, glm::vec3 eye, glm::vec3 target) {
  if (mesh.positions.empty() || mesh.triangles.empty()) throw InputError("inverted hull", "empty mesh");
  if (!(params.t_min >= 0.0f) || !(params.t_max >= 0.0f))
    throw InputError("inverted hull", "outline widths t_min and t_max must be non-negative");
  const size_t n = mesh.positions.size();
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= n || t.y >= n || t.z >= n) throw InputError("inverted hull", "triangle index out of range");

  const OutlineNormals directions = outline_normals(mesh);
  const float radius = bounding_sphere(mesh).radius;
  const float reference = glm::length(eye - target);
  Mesh hull;
  hull.positions.resize(n);
  hull.normals.resize(n);
  hull.colors =
      mesh.colors.size() == n ? mesh.colors : std::vector<glm::vec4>(n, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3& p = mesh.positions[i];
    const float e = hull_extrusion(hull.colors[i].r, params.t_min, params.t_max, radius,
                                   params.constant_width, glm::length(eye - p), reference);
    hull.positions[i] = p + directions.normals[i] * e;
    hull.normals[i] = -directions.normals[i];
  }
  hull.triangles.reserve(mesh.triangles.size());
  for (const glm::uvec3& t : mesh.triangles) hull.triangles.push_back({t.x, t.z, t.y});
  hull.face_objects = mesh.face_objects;
  return hull;
}

}  // namespace relievo
