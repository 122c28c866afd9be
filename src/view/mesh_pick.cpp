#include "view/mesh_pick.h"

#include <cmath>
#include <limits>

namespace relievo::view {

std::optional<MeshHit> pick_mesh(const Mesh& mesh, const Ray& ray) {
  std::optional<MeshHit> best;
  float best_t = std::numeric_limits<float>::infinity();
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 a = mesh.positions[t.x];
    const glm::vec3 e1 = mesh.positions[t.y] - a, e2 = mesh.positions[t.z] - a;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float determinant = glm::dot(e1, p);
    if (std::abs(determinant) < 1e-12f) continue;
    const float inverse = 1.0f / determinant;
    const glm::vec3 s = ray.origin - a;
    const float u = glm::dot(s, p) * inverse;
    if (u < 0.0f || u > 1.0f) continue;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(ray.direction, q) * inverse;
    if (v < 0.0f || u + v > 1.0f) continue;
    const float distance = glm::dot(e2, q) * inverse;
    if (distance <= 0.0f || distance >= best_t) continue;
    best_t = distance;
    best = MeshHit{ray.origin + distance * ray.direction, distance, uint32_t(f), {1.0f - u - v, u, v}};
  }
  return best;
}

}  // namespace relievo::view
