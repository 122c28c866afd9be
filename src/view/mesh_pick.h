// pick_mesh: the first triangle a ray hits (CPU, brute force Möller–Trumbore over every triangle, fast
// enough for one pick per frame on models of the size of the Stanford bunny).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

#include "mesh/mesh.h"
#include "view/orbit_camera.h"

namespace relievo::view {

struct MeshHit {
  glm::vec3 position{0.0f};     ///< model space
  float distance = 0.0f;        ///< along the ray
  uint32_t triangle = 0;        ///< index into mesh.triangles
  glm::vec3 barycentric{0.0f};  ///< weights of the triangle's three vertices
};

/// The nearest hit in front of the ray origin (both faces count), or nothing.
std::optional<MeshHit> pick_mesh(const Mesh& mesh, const Ray& ray);

}  // namespace relievo::view
