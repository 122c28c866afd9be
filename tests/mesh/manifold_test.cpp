// edge_topology: closed and open manifolds pass; the ways a mesh stops being a manifold each fail.
#include "mesh/manifold.h"

#include <gtest/gtest.h>

#include "helpers.h"

namespace relievo {
namespace {

EdgeTopology topology_of(const Mesh& m) {
  return edge_topology(m.positions.size(), m.triangles);
}

TEST(EdgeTopology, ClosedCubeHasNoBoundary) {
  const EdgeTopology t = topology_of(test::make_cube());
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(t.edges.size(), 18u);  // V − E + F = 8 − 18 + 12 = 2
  EXPECT_EQ(t.boundary_edges, 0u);
  for (int64_t next : t.boundary_next) EXPECT_EQ(next, -1);
}

TEST(EdgeTopology, QuadBoundaryIsOneCounterClockwiseLoop) {
  const Mesh quad = test::make_quad();
  const EdgeTopology t = topology_of(quad);
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(t.edges.size(), 5u);
  EXPECT_EQ(t.boundary_edges, 4u);
  // Following boundary_next from vertex 0 visits all four corners and comes back.
  size_t v = 0, steps = 0;
  do {
    ASSERT_GE(t.boundary_next[v], 0);
    v = size_t(t.boundary_next[v]);
  } while (v != 0 && ++steps < 8);
  EXPECT_EQ(steps, 3u);
  for (size_t k = 1; k < t.edges.size(); ++k) {  // ordered by (min, max)
    const glm::uvec2 a = t.edges[k - 1], b = t.edges[k];
    EXPECT_LT(std::make_pair(std::min(a.x, a.y), std::max(a.x, a.y)),
              std::make_pair(std::min(b.x, b.y), std::max(b.x, b.y)));
  }
}

TEST(EdgeTopology, NonManifoldMeshesFail) {
  EXPECT_FALSE(topology_of(test::make_bow_tie()).manifold);  // two fans at one vertex

  Mesh flipped = test::make_quad();
  std::swap(flipped.triangles[1].y, flipped.triangles[1].z);  // both run the diagonal the same way
  EXPECT_FALSE(topology_of(flipped).manifold);

  Mesh fin = test::make_quad();  // a third triangle on the diagonal
  fin.positions.push_back({0, 0, 1});
  fin.triangles.push_back({fin.triangles[0].x, fin.triangles[0].z, 4});
  EXPECT_FALSE(topology_of(fin).manifold);

  Mesh loose = test::make_quad();
  loose.positions.push_back({5, 5, 5});
  EXPECT_FALSE(topology_of(loose).manifold);  // an unused vertex

  EXPECT_FALSE(edge_topology(3, std::vector<glm::uvec3>{{0, 1, 1}}).manifold);  // a repeated vertex
}

}  // namespace
}  // namespace relievo
