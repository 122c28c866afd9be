#include "relief/normals.h"

#include <gtest/gtest.h>

#include <cmath>

#include "relief/inflate.h"
#include "relief/outline_shapes.h"
#include "relief/triangulate.h"

namespace relievo {

namespace {

// Angle-weighted normals written plainly, with the library's atan2.
std::vector<glm::vec3> plain_normals(const std::vector<glm::vec3>& p,
                                     const std::vector<glm::uvec3>& triangles) {
  std::vector<glm::dvec3> sum(p.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 face = glm::cross(glm::dvec3(p[t.y] - p[t.x]), glm::dvec3(p[t.z] - p[t.x]));
    if (!(glm::length(face) > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 a = p[t[(k + 1) % 3]] - p[t[k]], b = p[t[(k + 2) % 3]] - p[t[k]];
      sum[t[k]] += std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * glm::normalize(face);
    }
  }
  std::vector<glm::vec3> n(p.size(), glm::vec3(0, 0, 1));
  for (size_t v = 0; v < p.size(); ++v)
    if (glm::length(sum[v]) > 0.0) n[v] = glm::vec3(glm::normalize(sum[v]));
  return n;
}

}  // namespace

TEST(Normals, MatchAPlainAngleWeightedSumOnInflatedStrokes) {
  Rng rng(5, 0);
  for (int i = 0; i < 6; ++i) {
    const Polygon p = test::noisy_star(rng, {0.5f, 0.5f}, 0.01f, 0.04f, 3 + i, 61 + 13 * i, 0.1f);
    const StrokeMesh mesh = inflate(spine(triangulate(p).mesh), {}, glm::vec3(0.5f)).mesh;
    const std::vector<glm::vec3> plain = plain_normals(mesh.positions, mesh.triangles);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (size_t v = 0; v < plain.size(); ++v) {
      EXPECT_NEAR(glm::length(mesh.normals[v]), 1.0f, 1e-5f) << v;
      EXPECT_GT(glm::dot(mesh.normals[v], plain[v]), 1.0f - 1e-4f) << v;
    }
  }
}

TEST(Normals, AnyTriangleCountAndDegenerateFaces) {
  // 1 to 9 triangles of a fan (not all groups of four), plus a zero-area one that must be ignored.
  for (unsigned n = 1; n <= 9; ++n) {
    std::vector<glm::vec3> p{{0, 0, 1}};
    std::vector<glm::uvec3> t;
    for (unsigned k = 0; k <= n; ++k) {
      const float a = 0.5f * float(k);
      p.push_back({std::cos(a), std::sin(a), 0.0f});
    }
    for (unsigned k = 0; k < n; ++k) t.push_back({0u, k + 1, k + 2});
    t.push_back({1u, 1u, 2u});
    const std::vector<glm::vec3> normals = vertex_normals(p, t), plain = plain_normals(p, t);
    for (size_t v = 0; v < p.size(); ++v)
      EXPECT_GT(glm::dot(normals[v], plain[v]), 1.0f - 1e-4f) << n << " " << v;
  }
  const std::vector<glm::vec3> lonely = vertex_normals(std::vector<glm::vec3>{{0, 0, 0}}, {});
  EXPECT_EQ(lonely[0], glm::vec3(0, 0, 1));
}

}  // namespace relievo
