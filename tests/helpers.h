// Tiny meshes and inputs built in code, shared by the tests and benchmarks.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "mesh/mesh.h"

namespace relievo::test {

/// Folder of the third-party meshes (../shared/models); empty path when absent.
inline std::filesystem::path shared_models_dir() {
  const std::filesystem::path dir(RELIEVO_SHARED_MODELS_DIR);
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path();
}

/// A fresh, empty folder for one test's output files.
inline std::filesystem::path output_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(RELIEVO_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Fills normals with the unit direction from the origin (exact for spheres centred there) and colours
/// with opaque white unless set.
inline void finish_radial(Mesh* mesh) {
  mesh->normals.clear();
  for (const glm::vec3& p : mesh->positions) mesh->normals.push_back(glm::normalize(p));
  if (mesh->colors.size() != mesh->positions.size()) mesh->colors.assign(mesh->positions.size(), glm::vec4(1.0f));
}

/// The axis-aligned cube [-h, h]^3, 8 shared vertices, 12 outward-facing (counter-clockwise) triangles.
inline Mesh make_cube(float h = 1.0f) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h});
  const unsigned quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  finish_radial(&m);
  return m;
}

/// A UV sphere of the given radius centred at the origin: `rings` latitude bands, `segments` longitudes,
/// outward-facing. Colour red = 1 on the +x half and 0 on the -x half when `half_red`.
inline Mesh make_sphere(float radius = 1.0f, int rings = 32, int segments = 64, bool half_red = false) {
  Mesh m;
  const float pi = std::numbers::pi_v<float>;
  m.positions.push_back({0.0f, radius, 0.0f});
  for (int r = 1; r < rings; ++r) {
    const float theta = pi * float(r) / float(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * pi * float(s) / float(segments);
      m.positions.push_back(radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                               -std::sin(theta) * std::sin(phi)));
    }
  }
  m.positions.push_back({0.0f, -radius, 0.0f});
  const auto ring_vertex = [&](int r, int s) { return unsigned(1 + (r - 1) * segments + (s % segments)); };
  const unsigned south = unsigned(m.positions.size() - 1);
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0u, ring_vertex(1, s), ring_vertex(1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      m.triangles.push_back({ring_vertex(r, s), ring_vertex(r + 1, s), ring_vertex(r + 1, s + 1)});
      m.triangles.push_back({ring_vertex(r, s), ring_vertex(r + 1, s + 1), ring_vertex(r, s + 1)});
    }
    m.triangles.push_back({ring_vertex(rings - 1, s), south, ring_vertex(rings - 1, s + 1)});
  }
  finish_radial(&m);
  if (half_red)
    for (size_t i = 0; i < m.positions.size(); ++i)
      m.colors[i] = m.positions[i].x >= 0.0f ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 1, 1);
  return m;
}

/// A single triangle in the z = 0 plane.
inline Mesh make_triangle() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  m.normals.assign(3, glm::vec3(0, 0, 1));
  m.colors.assign(3, glm::vec4(1.0f));
  return m;
}

/// Two triangles sharing one vertex only (a non-manifold "bow tie").
inline Mesh make_bow_tie() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}};
  m.triangles = {{0, 2, 1}, {0, 3, 4}};
  m.normals.assign(5, glm::vec3(0, 0, 1));
  m.colors.assign(5, glm::vec4(1.0f));
  return m;
}

/// The square [-h, h]^2 in the z = 0 plane, facing +z: two counter-clockwise triangles sharing the
/// diagonal from (-h, -h) to (h, h); colour opaque white.
inline Mesh make_quad(float h = 1.0f) {
  Mesh m;
  m.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.colors.assign(4, glm::vec4(1.0f));
  return m;
}

}  // namespace relievo::test
