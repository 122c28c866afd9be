#include "mesh/normals.h"

#include <algorithm>
#include <cmath>

#include "core/float4.h"

namespace relievo {

namespace {

// The angle between two edge vectors, robust near 0 and pi (atan2 instead of acos of a dot product).
float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// fast_vertex_normals works on four triangles at once, one per SIMD lane. Each lane does exactly the
// arithmetic of glm's vec3 functions, in the same order (and IEEE division and square root are correctly
// rounded in SIMD as in scalar code), so the result is bit for bit that of one triangle at a time. The
// helpers are forced inline: out of line, GCC passes the vectors through memory and loses most of the gain.
namespace stdx = std::experimental;

/// Four points (or vectors), one per lane.
struct Lanes3 {
  Float4 x, y, z;
};

[[gnu::always_inline]] inline Lanes3 operator-(const Lanes3& a, const Lanes3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[gnu::always_inline]] inline Lanes3 operator-(const Lanes3& a) {
  return {-a.x, -a.y, -a.z};
}
[[gnu::always_inline]] inline Float4 dot(const Lanes3& a, const Lanes3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] inline Lanes3 cross(const Lanes3& a, const Lanes3& b) {  // glm::cross, lane by lane
  return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}

// Corner k of four triangles.
[[gnu::always_inline]] inline Lanes3 corners(std::span<const glm::vec3> p, const glm::uvec3 (&t)[4], int k) {
  const glm::vec3 q[4] = {p[t[0][k]], p[t[1][k]], p[t[2][k]], p[t[3][k]]};
  return {Float4([&](auto j) { return q[j].x; }), Float4([&](auto j) { return q[j].y; }),
          Float4([&](auto j) { return q[j].z; })};
}

// atan2(y, x) for y > 0 (the corner angle of a triangle, in (0, π)), within 1e-5 rad: a polynomial for
// atan on [−1, 1] (Abramowitz & Stegun 4.4.49-style minimax) — plenty for weighting normals, and no libm
// call. With a = atan(min(|x|, y) / max(|x|, y)): steep corners (|x| ≤ y) are π/2 ∓ a, the others a or
// π − a by the sign of x — the values of π/2 − atan(x / y) and atan(y / x) (+ π) exactly, as the
// polynomial is odd.
[[gnu::always_inline]] inline Float4 corner_angle(const Float4& y, const Float4& x) {
  constexpr float kHalfPi = 1.57079633f, kPi = 3.14159265f;
  const Float4 magnitude = stdx::abs(x);
  const auto steep = magnitude <= y, obtuse = x < 0.0f;
  Float4 numerator = y, denominator = magnitude;
  stdx::where(steep, numerator) = magnitude;
  stdx::where(steep, denominator) = y;
  const Float4 a = numerator / denominator, a2 = a * a;
  Float4 atan =
      a * (0.9998660f + a2 * (-0.3302995f + a2 * (0.1801410f + a2 * (-0.0851330f + a2 * 0.0208351f))));
  stdx::where(steep ^ obtuse, atan) = -atan;
  Float4 base = 0.0f;
  stdx::where(obtuse, base) = kPi;
  stdx::where(steep, base) = kHalfPi;
  return base + atan;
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

std::vector<glm::vec3> fast_vertex_normals(std::span<const glm::vec3> positions,
                                           std::span<const glm::uvec3> triangles) {
  // Accumulate in 16-byte vectors: read-modify-write of 12-byte vec3s that neighbouring triangles share
  // defeats store-to-load forwarding.
  std::vector<Float4> sum(positions.size(), Float4(0.0f));
  for (size_t first = 0; first < triangles.size(); first += 4) {
    // A short last group repeats its first triangle in the spare lanes, which are then left out.
    const size_t count = std::min<size_t>(4, triangles.size() - first);
    glm::uvec3 t[4];
    for (size_t j = 0; j < 4; ++j) t[j] = triangles[first + (j < count ? j : 0)];
    const Lanes3 p0 = corners(positions, t, 0), p1 = corners(positions, t, 1), p2 = corners(positions, t, 2);
    const Lanes3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;  // edge k leaves corner k
    const Lanes3 face = cross(e0, -e2);
    const Float4 twice_area = stdx::sqrt(dot(face, face));
    const Lanes3 unit{face.x / twice_area, face.y / twice_area, face.z / twice_area};
    // At every corner |a × b| is twice the area, so each angle is atan2(2·area, a · b).
    // The third angle is what the other two leave of π.
    const Float4 a0 = corner_angle(twice_area, -dot(e0, e2)), a1 = corner_angle(twice_area, -dot(e1, e0));
    Float4 a2 = 3.14159265f - a0 - a1;
    stdx::where(!(a2 > 0.0f), a2) = 0.0f;  // std::max(0, a2)
    const Lanes3 w[3] = {{a0 * unit.x, a0 * unit.y, a0 * unit.z},
                         {a1 * unit.x, a1 * unit.y, a1 * unit.z},
                         {a2 * unit.x, a2 * unit.y, a2 * unit.z}};
    for (size_t j = 0; j < count; ++j) {  // in triangle order, as one triangle at a time would add them
      if (!(twice_area[j] > 0.0f)) continue;
      for (int k = 0; k < 3; ++k)
        sum[t[j][k]] += Float4([&](auto i) {
          return i == 0 ? w[k].x[j] : i == 1 ? w[k].y[j] : i == 2 ? w[k].z[j] : 0.0f;
        });
    }
  }
  std::vector<glm::vec3> normals(positions.size());
  for (size_t v = 0; v < sum.size(); ++v) {
    const glm::vec3 n(sum[v][0], sum[v][1], sum[v][2]);
    const float len = glm::length(n);
    normals[v] = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

}  // namespace relievo
