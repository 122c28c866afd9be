// Stroke meshes built in code for the compose, render and export tests and benchmarks: tessellated domes
// (discs inflated on an elliptic profile, like an inflated round stroke) in relief space.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>
#include <vector>

#include "core/rng.h"
#include "relief/stroke_mesh.h"

namespace relievo::test {

/// Angle-weighted vertex normals of a stroke mesh (what the relief stage computes).
inline void stroke_mesh_normals(StrokeMesh* mesh) {
  mesh->normals.assign(mesh->positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3& t : mesh->triangles) {
    const unsigned v[3] = {t.x, t.y, t.z};
    const glm::vec3 face = glm::cross(mesh->positions[v[1]] - mesh->positions[v[0]],
                                      mesh->positions[v[2]] - mesh->positions[v[0]]);
    if (glm::length(face) <= 0.0f) continue;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 a = glm::normalize(mesh->positions[v[(k + 1) % 3]] - mesh->positions[v[k]]);
      const glm::vec3 b = glm::normalize(mesh->positions[v[(k + 2) % 3]] - mesh->positions[v[k]]);
      mesh->normals[v[k]] += glm::normalize(face) * std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
    }
  }
  for (glm::vec3& n : mesh->normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
}

/// A disc of radius `radius` centred at relief point `center`, lifted to z = height·sqrt(1 − (r/R)²)
/// (a quarter-ellipse profile; the boundary ring at z = 0), `rings` × `segments`, counter-clockwise from +z.
inline StrokeMesh make_dome(glm::vec2 center, float radius, float height,
                            glm::vec3 color = glm::vec3(0.8f, 0.3f, 0.2f), int rings = 8, int segments = 24,
                            float weight = 1.0f, uint32_t group = 0) {
  StrokeMesh m;
  m.group = group;
  m.weight = weight;
  m.positions.push_back({center, height});
  m.boundary.push_back(0);
  m.spine.push_back(1);
  for (int r = 1; r <= rings; ++r) {
    const float rho = float(r) / float(rings);
    const float z = r == rings ? 0.0f : height * std::sqrt(std::max(0.0f, 1.0f - rho * rho));
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * std::numbers::pi_v<float> * float(s) / float(segments);
      m.positions.push_back({center + radius * rho * glm::vec2(std::cos(phi), std::sin(phi)), z});
      m.boundary.push_back(r == rings ? 1 : 0);
      m.spine.push_back(0);
    }
  }
  const auto ring = [&](int r, int s) { return unsigned(1 + (r - 1) * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0u, ring(1, s), ring(1, s + 1)});
    for (int r = 1; r < rings; ++r) {
      m.triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      m.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  }
  m.colors.assign(m.positions.size(), color);
  stroke_mesh_normals(&m);
  return m;
}

/// `count` random domes over the canvas [0,1]×[0,aspect] with radii in [r_min, r_max] and height
/// ratio·radius, random colours and weights; deterministic for a seed.
inline std::vector<StrokeMesh> make_random_domes(int count, uint64_t seed, float aspect = 1.0f,
                                                 float r_min = 0.01f, float r_max = 0.04f,
                                                 float ratio = 0.15f) {
  Rng rng(seed, 7);
  std::vector<StrokeMesh> meshes;
  for (int i = 0; i < count; ++i) {
    const float radius = rng.uniform(r_min, r_max);
    const glm::vec2 c(rng.uniform(radius, 1.0f - radius), rng.uniform(radius, aspect - radius));
    const glm::vec3 color(rng.uniform(), rng.uniform(), rng.uniform());
    meshes.push_back(
        make_dome(c, radius, ratio * radius, color, 6, 18, rng.uniform(0.1f, 10.0f), uint32_t(i)));
  }
  return meshes;
}

}  // namespace relievo::test
