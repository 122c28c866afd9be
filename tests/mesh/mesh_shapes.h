// Test shapes for curvature and painting, built in code.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <map>
#include <numbers>
#include <tuple>

#include "mesh/mesh.h"
#include "mesh/normals.h"

namespace relievo::test {

/// The cube [-1, 1]³ with an n × n grid of quads (two triangles each) per face, vertices shared along
/// the edges, outward-facing. Angle-weighted normals; white colours.
inline Mesh make_grid_cube(int n) {
  Mesh m;
  std::map<std::tuple<int, int, int>, uint32_t> index;  // integer grid coordinates in [0, 2n]³
  const auto vertex = [&](glm::ivec3 g) {
    const auto [it, inserted] = index.try_emplace({g.x, g.y, g.z}, uint32_t(m.positions.size()));
    if (inserted) m.positions.push_back(glm::vec3(g) / float(n) - 1.0f);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          glm::ivec3 c[4];
          for (int k = 0; k < 4; ++k) {
            c[k][axis] = side * 2 * n;
            c[k][u] = 2 * (i + (k == 1 || k == 2));
            c[k][v] = 2 * (j + (k >= 2));
          }
          uint32_t q[4] = {vertex(c[0]), vertex(c[1]), vertex(c[2]), vertex(c[3])};
          if (side == 0) std::swap(q[1], q[3]);  // keep the -axis side facing outward
          m.triangles.push_back({q[0], q[1], q[2]});
          m.triangles.push_back({q[0], q[2], q[3]});
        }
    }
  for (glm::vec3& p : m.positions) p = glm::round(p * float(n)) / float(n);
  m.normals = vertex_normals(m.positions, m.triangles);
  m.colors.assign(m.positions.size(), glm::vec4(1.0f));
  return m;
}

/// Where a vertex of make_grid_cube(n) lies: on an edge or corner of the cube, deep inside a face (at least
/// two grid steps from every edge, so its two-ring is flat), or elsewhere.
enum class CubeSpot { edge, face, other };
inline CubeSpot cube_spot(const glm::vec3& p, int n) {
  int on_side = 0, deep = 0;
  for (int k = 0; k < 3; ++k) {
    on_side += std::abs(std::abs(p[k]) - 1.0f) < 1e-6f;
    deep += std::abs(p[k]) <= 1.0f - 4.0f / float(n) + 1e-6f;
  }
  if (on_side >= 2) return CubeSpot::edge;
  return on_side == 1 && deep == 2 ? CubeSpot::face : CubeSpot::other;
}

/// An open cylinder around the z axis: `rings` + 1 circles of `segments` vertices from z = -length/2 to
/// +length/2, outward-facing, radial normals; white colours.
inline Mesh make_cylinder(float radius, float length, int rings, int segments) {
  Mesh m;
  const float pi = std::numbers::pi_v<float>;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * pi * float(s) / float(segments);
      m.positions.push_back(
          {radius * std::cos(phi), radius * std::sin(phi), length * (float(r) / float(rings) - 0.5f)});
      m.normals.push_back({std::cos(phi), std::sin(phi), 0.0f});
    }
  const auto at = [segments](int r, int s) { return uint32_t(r * segments + (s % segments)); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({at(r, s), at(r, s + 1), at(r + 1, s + 1)});
      m.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r + 1, s)});
    }
  m.colors.assign(m.positions.size(), glm::vec4(1.0f));
  return m;
}

/// The total variation of the red channel as a piecewise-linear function on the surface:
/// the sum over triangles of area × |gradient of red| (a sharp border scores its length).
inline double red_total_variation(const Mesh& m) {
  double total = 0.0;
  for (const glm::uvec3& t : m.triangles) {
    const glm::dvec3 a(m.positions[t.x]), b(m.positions[t.y]), c(m.positions[t.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double twice_area = glm::length(n);
    if (twice_area <= 0.0) continue;
    const glm::dvec3 unit = n / twice_area;
    // Gradient of the linear interpolant: sum of value × (normal × opposite edge) / (2 area).
    const glm::dvec3 gradient = (double(m.colors[t.x].r) * glm::cross(unit, c - b) +
                                 double(m.colors[t.y].r) * glm::cross(unit, a - c) +
                                 double(m.colors[t.z].r) * glm::cross(unit, b - a)) /
                                twice_area;
    total += 0.5 * twice_area * glm::length(gradient);
  }
  return total;
}

}  // namespace relievo::test
