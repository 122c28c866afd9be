#include "mesh/mesh.h"

#include <algorithm>
#include <cmath>

namespace relievo {

uint32_t Mesh::object_count() const {
  if (face_objects.empty()) return triangles.empty() ? 0u : 1u;
  return 1u + *std::max_element(face_objects.begin(), face_objects.end());
}

BoundingSphere bounding_sphere(const Mesh& mesh) {
  BoundingSphere sphere;
  if (mesh.positions.empty()) return sphere;
  glm::vec3 lo = mesh.positions.front(), hi = lo;
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  sphere.center = 0.5f * (lo + hi);
  float r2 = 0.0f;
  for (const glm::vec3& p : mesh.positions) {
    const glm::vec3 d = p - sphere.center;
    r2 = std::max(r2, glm::dot(d, d));
  }
  sphere.radius = std::sqrt(r2);
  return sphere;
}

}  // namespace relievo
