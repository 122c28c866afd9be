// vertex_normals: angle weighting makes a vertex normal independent of how its faces are triangulated;
// fast_vertex_normals: the same normals to 1e-4, for any triangle count.
#include "mesh/normals.h"

#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"

namespace relievo {
namespace {

TEST(VertexNormals, CubeCornersPointAlongTheDiagonal) {
  const Mesh cube = test::make_cube();
  const std::vector<glm::vec3> normals = vertex_normals(cube.positions, cube.triangles);
  for (size_t v = 0; v < cube.vertex_count(); ++v)
    EXPECT_NEAR(glm::distance(normals[v], glm::normalize(cube.positions[v])), 0.0f, 1e-6f) << v;
}

TEST(VertexNormals, IndependentOfTheTriangulation) {
  // A corner of three faces (+x, +y, +z quads meeting at the origin's opposite corner), once with one
  // triangle per face fan at the corner and once with the +z face split into three triangles there.
  // Angle weighting gives the diagonal both times; area or count weighting would not.
  const std::vector<glm::vec3> positions = {{1, 1, 1}, {0, 1, 1}, {1, 0, 1},
                                            {1, 1, 0}, {0, 0, 1}, {0.5f, 0, 1}};
  const std::vector<glm::uvec3> coarse = {{0, 1, 4}, {0, 4, 2}, {0, 2, 3}, {0, 3, 1}};
  const std::vector<glm::uvec3> fine = {{0, 1, 4}, {0, 4, 5}, {0, 5, 2}, {0, 2, 3}, {0, 3, 1}};
  const glm::vec3 a = vertex_normals(positions, coarse)[0], b = vertex_normals(positions, fine)[0];
  EXPECT_NEAR(glm::distance(a, glm::normalize(glm::vec3(1, 1, 1))), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(a, b), 0.0f, 1e-6f);
}

TEST(VertexNormals, IsolatedAndDegenerateVerticesGetAUnitNormal) {
  const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 5, 5}};
  const std::vector<glm::vec3> normals =
      vertex_normals(positions, {{0, 1, 2}});  // collinear, plus a loose vertex
  for (const glm::vec3& n : normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(FastVertexNormals, MatchTheDoublePrecisionOnesForAnyTriangleCount) {
  // 1 to 9 triangles of a fan (so not always whole groups of four), plus a zero-area one that must be
  // ignored.
  for (unsigned n = 1; n <= 9; ++n) {
    std::vector<glm::vec3> p{{0, 0, 1}};
    std::vector<glm::uvec3> t;
    for (unsigned k = 0; k <= n; ++k) {
      const float a = 0.5f * float(k);
      p.push_back({std::cos(a), std::sin(a), 0.0f});
    }
    for (unsigned k = 0; k < n; ++k) t.push_back({0u, k + 1, k + 2});
    t.push_back({1u, 1u, 2u});
    const std::vector<glm::vec3> fast = fast_vertex_normals(p, t), exact = vertex_normals(p, t);
    for (size_t v = 0; v < p.size(); ++v) {
      EXPECT_NEAR(glm::length(fast[v]), 1.0f, 1e-5f) << n << " " << v;
      EXPECT_GT(glm::dot(fast[v], exact[v]), 1.0f - 1e-4f) << n << " " << v;
    }
  }
}

TEST(FastVertexNormals, MatchOnACubeAndLeaveLooseVerticesUp) {
  Mesh cube = test::make_cube();
  cube.positions.push_back({7, 7, 7});  // used by no triangle
  const std::vector<glm::vec3> fast = fast_vertex_normals(cube.positions, cube.triangles);
  const std::vector<glm::vec3> exact = vertex_normals(cube.positions, cube.triangles);
  for (size_t v = 0; v + 1 < cube.positions.size(); ++v)
    EXPECT_GT(glm::dot(fast[v], exact[v]), 1.0f - 1e-4f) << v;
  EXPECT_EQ(fast.back(), glm::vec3(0, 0, 1));
  EXPECT_TRUE(fast_vertex_normals(std::vector<glm::vec3>{}, {}).empty());
}

}  // namespace
}  // namespace relievo
