// vertex_corners: every corner listed once, at its own vertex, in mesh order; vertex_adjacency: welded
// one-rings that are sorted, free of repeats and symmetric, seams included.
#include "mesh/vertex_adjacency.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "helpers.h"

namespace relievo {
namespace {

TEST(VertexCorners, EveryCornerOnceAtItsVertexInMeshOrder) {
  const Mesh sphere = test::make_sphere(1.0f, 6, 9);
  const VertexCorners at = vertex_corners(sphere.vertex_count(), sphere.triangles);
  ASSERT_EQ(at.start.size(), sphere.vertex_count() + 1);
  ASSERT_EQ(at.corners.size(), 3 * sphere.triangles.size());
  std::vector<int> seen(at.corners.size(), 0);
  for (uint32_t v = 0; v < sphere.vertex_count(); ++v) {
    EXPECT_TRUE(std::is_sorted(at.corners.begin() + at.start[v], at.corners.begin() + at.start[v + 1]));
    for (uint32_t i = at.start[v]; i < at.start[v + 1]; ++i) {
      const uint32_t c = at.corners[i];
      EXPECT_EQ(sphere.triangles[c / 3][c % 3], v);
      ++seen[c];
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

TEST(VertexCorners, RepeatedAndUnusedVertices) {
  const std::vector<glm::uvec3> triangles = {{0, 0, 1}, {1, 2, 0}};
  const VertexCorners at = vertex_corners(4, triangles);
  EXPECT_EQ(at.count(0), 3u);  // twice in the first triangle, once in the second
  EXPECT_EQ(at.count(1), 2u);
  EXPECT_EQ(at.count(3), 0u);
  EXPECT_EQ(std::vector<uint32_t>(at.corners.begin(), at.corners.begin() + 3),
            (std::vector<uint32_t>{0, 1, 5}));
  EXPECT_TRUE(vertex_corners(2, {}).corners.empty());
}

TEST(VertexAdjacency, WeldedOneRingsAreSortedUniqueAndSymmetric) {
  // The cube with every face's corners as vertices of their own: 24 vertices, 8 positions.
  const Mesh cube = test::make_cube();
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  for (const glm::uvec3& t : cube.triangles) {
    const uint32_t first = uint32_t(positions.size());
    for (int k = 0; k < 3; ++k) positions.push_back(cube.positions[t[k]]);
    triangles.push_back({first, first + 1, first + 2});
  }
  const VertexAdjacency split = vertex_adjacency(positions, triangles);
  const VertexAdjacency shared = vertex_adjacency(cube.positions, cube.triangles);
  ASSERT_EQ(split.group_count(), 8u);
  ASSERT_EQ(shared.group_count(), 8u);
  for (uint32_t g = 0; g < 8; ++g) {
    EXPECT_TRUE(std::is_sorted(split.begin(g), split.end(g)));
    EXPECT_EQ(std::adjacent_find(split.begin(g), split.end(g)), split.end(g));
    for (const uint32_t* n = split.begin(g); n != split.end(g); ++n) {
      EXPECT_NE(*n, g);
      EXPECT_TRUE(std::binary_search(split.begin(*n), split.end(*n), g));
    }
    // Welding recovers the one-rings of the cube with shared vertices (same positions, so same groups).
    const uint32_t v = shared.representative[g];
    const uint32_t h =
        split.group[std::find(positions.begin(), positions.end(), cube.positions[v]) - positions.begin()];
    std::vector<glm::vec3> a, b;
    for (const uint32_t* n = shared.begin(g); n != shared.end(g); ++n)
      a.push_back(cube.positions[shared.representative[*n]]);
    for (const uint32_t* n = split.begin(h); n != split.end(h); ++n)
      b.push_back(positions[split.representative[*n]]);
    const auto less = [](glm::vec3 p, glm::vec3 q) {
      return std::lexicographical_compare(&p.x, &p.x + 3, &q.x, &q.x + 3);
    };
    std::sort(a.begin(), a.end(), less);
    std::sort(b.begin(), b.end(), less);
    EXPECT_EQ(a, b) << g;
  }
}

}  // namespace
}  // namespace relievo
