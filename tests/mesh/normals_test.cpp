// vertex_normals: angle weighting makes a vertex normal independent of how its faces are triangulated.
#include "mesh/normals.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace relievo
