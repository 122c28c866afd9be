#include "relief/normals.h"

#include <algorithm>
#include <cmath>

namespace relievo {

namespace {

// atan2(y, x) for y > 0 (the corner angle of a triangle, in (0, π)), within 1e-5 rad: a polynomial for
// atan on [−1, 1] (Abramowitz & Stegun 4.4.49-style minimax) — plenty for weighting normals, and no libm
// call.
float corner_angle(float y, float x) {
  const auto atan_unit = [](float a) {
    const float a2 = a * a;
    return a * (0.9998660f + a2 * (-0.3302995f + a2 * (0.1801410f + a2 * (-0.0851330f + a2 * 0.0208351f))));
  };
  constexpr float kHalfPi = 1.57079633f, kPi = 3.14159265f;
  if (std::abs(x) <= y) return kHalfPi - atan_unit(x / y);
  const float a = atan_unit(y / x);
  return x > 0.0f ? a : kPi + a;
}

}  // namespace

std::vector<glm::vec3> vertex_normals(std::span<const glm::vec3> positions,
                                      std::span<const glm::uvec3> triangles) {
  // Accumulate in 16-byte vec4s: read-modify-write of 12-byte vec3s that neighbouring triangles share
  // defeats store-to-load forwarding and costs ~3× the whole loop.
  std::vector<glm::vec4> sum(positions.size(), glm::vec4(0.0f));
  for (const glm::uvec3& t : triangles) {
    const glm::vec3 p0 = positions[t.x], p1 = positions[t.y], p2 = positions[t.z];
    const glm::vec3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;  // edge k leaves corner k
    const glm::vec3 face = glm::cross(e0, -e2);
    const float twice_area = glm::length(face);
    if (!(twice_area > 0.0f)) continue;
    const glm::vec4 unit(face / twice_area, 0.0f);
    // At every corner |a × b| is twice the area, so each angle is atan2(2·area, a · b).
    // The third angle is what the other two leave of π.
    const float a0 = corner_angle(twice_area, -glm::dot(e0, e2)),
                a1 = corner_angle(twice_area, -glm::dot(e1, e0));
    sum[t.x] += a0 * unit;
    sum[t.y] += a1 * unit;
    sum[t.z] += std::max(0.0f, 3.14159265f - a0 - a1) * unit;
  }
  std::vector<glm::vec3> normals(positions.size());
  for (size_t v = 0; v < sum.size(); ++v) {
    const glm::vec3 n(sum[v]);
    const float len = glm::length(n);
    normals[v] = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

}  // namespace relievo
