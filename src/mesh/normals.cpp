#include "mesh/normals.h"

#include <algorithm>
#include <cmath>

namespace relievo {

namespace {

// The angle between two edge vectors, robust near 0 and pi (atan2 instead of acos of a dot product).
float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::uvec3>& triangles) {
  // Accumulate in double: large fans of thin triangles lose precision in float.
  std::vector<glm::dvec3> sums(positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : triangles) {
    const glm::vec3 corners[3] = {positions[t.x], positions[t.y], positions[t.z]};
    const glm::vec3 cross = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
    const float length = glm::length(cross);
    if (!(length > 0.0f)) continue;
    const glm::dvec3 face_normal = glm::dvec3(cross / length);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 to_next = corners[(k + 1) % 3] - corners[k];
      const glm::vec3 to_previous = corners[(k + 2) % 3] - corners[k];
      sums[t[k]] += double(angle_between(to_next, to_previous)) * face_normal;
    }
  }
  std::vector<glm::vec3> normals(positions.size());
  for (size_t i = 0; i < sums.size(); ++i) {
    const double length = glm::length(sums[i]);
    normals[i] = length > 0.0 ? glm::vec3(sums[i] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

}  // namespace relievo
