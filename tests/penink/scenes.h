// Scenes built in code for the pen-and-ink tests: boxes with flat faces, a torus, meshes joined as
// objects, and the distances from outline points to projected 3-D segments.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

#include "canvas/camera.h"
#include "mesh/mesh.h"

namespace relievo::test {

struct Segment3 {
  glm::vec3 a, b;
};

/// An axis-aligned box with 4 vertices per face (flat normals), outward-facing; `open_top` leaves out +y.
inline Mesh make_flat_box(glm::vec3 lo, glm::vec3 hi, bool open_top = false) {
  Mesh m;
  const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}};
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; ++f) {
    if (open_top && f == 3) continue;
    const unsigned base = unsigned(m.positions.size());
    for (int k = 0; k < 4; ++k) m.positions.push_back(c[quads[f][k]]);
    const glm::vec3 n =
        glm::normalize(glm::cross(c[quads[f][1]] - c[quads[f][0]], c[quads[f][2]] - c[quads[f][0]]));
    for (int k = 0; k < 4; ++k) m.normals.push_back(n);
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  }
  m.colors.assign(m.positions.size(), glm::vec4(1.0f));
  return m;
}

/// A torus around the y axis: major radius R, minor radius r, outward-facing.
inline Mesh make_torus(float R, float r, int major = 96, int minor = 48) {
  Mesh m;
  const float tau = 2.0f * std::numbers::pi_v<float>;
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) {
      const float u = tau * float(i) / float(major), v = tau * float(j) / float(minor);
      const glm::vec3 ring(std::cos(u), 0.0f, std::sin(u));
      const glm::vec3 n = std::cos(v) * ring + glm::vec3(0.0f, std::sin(v), 0.0f);
      m.positions.push_back(R * ring + r * n);
      m.normals.push_back(n);
    }
  const auto id = [&](int i, int j) { return unsigned((i % major) * minor + (j % minor)); };
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) {
      m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  m.colors.assign(m.positions.size(), glm::vec4(1.0f));
  return m;
}

/// Appends `part` to `scene` as object `object`.
inline void add_object(Mesh* scene, const Mesh& part, uint32_t object) {
  const unsigned base = unsigned(scene->positions.size());
  if (scene->face_objects.size() < scene->triangles.size())
    scene->face_objects.resize(scene->triangles.size(), 0);
  scene->positions.insert(scene->positions.end(), part.positions.begin(), part.positions.end());
  scene->normals.insert(scene->normals.end(), part.normals.begin(), part.normals.end());
  scene->colors.insert(scene->colors.end(), part.colors.begin(), part.colors.end());
  for (const glm::uvec3& t : part.triangles) {
    scene->triangles.push_back(t + glm::uvec3(base));
    scene->face_objects.push_back(object);
  }
}

/// The mesh edges between a face turned toward `eye` and one turned away (welded by position): the
/// polygonal mesh's contour generator.
inline std::vector<Segment3> contour_edges(const Mesh& m, glm::vec3 eye) {
  std::map<std::array<float, 3>, unsigned> weld;
  std::vector<unsigned> group(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i)
    group[i] = weld.emplace(std::array<float, 3>{m.positions[i].x, m.positions[i].y, m.positions[i].z},
                            unsigned(weld.size()))
                   .first->second;
  std::map<std::pair<unsigned, unsigned>, std::vector<size_t>> faces;
  for (size_t f = 0; f < m.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const unsigned a = group[m.triangles[f][k]], b = group[m.triangles[f][(k + 1) % 3]];
      faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  const auto facing = [&](size_t f) {
    const glm::uvec3 t = m.triangles[f];
    const glm::vec3 n = glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    return glm::dot(n, eye - m.positions[t.x]) > 0.0f;
  };
  std::vector<Segment3> result;
  for (const auto& [key, list] : faces) {
    const bool boundary = list.size() == 1;
    if (!boundary && facing(list[0]) == facing(list[1])) continue;
    if (boundary && !facing(list[0])) continue;
    const glm::uvec3 t = m.triangles[list[0]];
    for (int k = 0; k < 3; ++k)
      if (std::min(group[t[k]], group[t[(k + 1) % 3]]) == key.first &&
          std::max(group[t[k]], group[t[(k + 1) % 3]]) == key.second) {
        result.push_back({m.positions[t[k]], m.positions[t[(k + 1) % 3]]});
        break;
      }
  }
  return result;
}

/// Points every `step` pixels along the projections of the segments (in front of the camera).
inline std::vector<glm::vec2> projected_samples(const std::vector<Segment3>& segments, const Camera& camera,
                                                float step = 0.25f) {
  std::vector<glm::vec2> points;
  for (const Segment3& s : segments) {
    const glm::vec3 a = camera.project(s.a), b = camera.project(s.b);
    const int n = std::max(1, int(std::ceil(glm::length(glm::vec2(b - a)) / step)));
    for (int k = 0; k <= n; ++k)
      points.push_back(glm::vec2(camera.project(glm::mix(s.a, s.b, float(k) / float(n)))));
  }
  return points;
}

/// Distance from p to the nearest of the points (brute force).
inline float nearest_distance(glm::vec2 p, const std::vector<glm::vec2>& points) {
  float best = std::numeric_limits<float>::infinity();
  for (const glm::vec2& q : points) best = std::min(best, glm::length(p - q));
  return best;
}

}  // namespace relievo::test
