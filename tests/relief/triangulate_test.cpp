#include "relief/triangulate.h"

#include <gtest/gtest.h>

#include "relief/outline_shapes.h"

namespace relievo {

namespace {

double area2(const FlatMesh& m, size_t f) {
  const glm::dvec2 a(m.vertices[m.triangles[f].x]), b(m.vertices[m.triangles[f].y]),
      c(m.vertices[m.triangles[f].z]);
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Inside-ness, orientation, adjacency symmetry and exact area cover of a triangulation of `p`.
void expect_valid(const Polygon& p, const FlatMesh& m) {
  ASSERT_EQ(m.vertices.size(), p.points.size());
  ASSERT_EQ(m.triangles.size(), p.points.size() + 2 * (p.loop_count() - 1) - 2);
  double total = 0.0;
  size_t boundary_edges = 0;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    EXPECT_GT(area2(m, f), 0.0);
    total += area2(m, f);
    const glm::vec2 c =
        (m.vertices[m.triangles[f].x] + m.vertices[m.triangles[f].y] + m.vertices[m.triangles[f].z]) / 3.0f;
    EXPECT_TRUE(contains(p.loop(0), c));
    for (size_t l = 1; l < p.loop_count(); ++l) EXPECT_FALSE(contains(p.loop(l), c));
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = m.triangles[f][k], v = m.triangles[f][(k + 1) % 3];
      if (m.neighbors[f][k] < 0) {
        ++boundary_edges;
        EXPECT_TRUE(p.next(u) == v || p.next(v) == u);  // outline edges only
      } else {
        const glm::uvec3 g = m.triangles[size_t(m.neighbors[f][k])];
        bool back = false;
        for (int j = 0; j < 3; ++j) back |= g[j] == v && g[(j + 1) % 3] == u;
        EXPECT_TRUE(back);
      }
    }
  }
  EXPECT_EQ(boundary_edges, p.points.size());
  double expected = 0.0;
  for (size_t l = 0; l < p.loop_count(); ++l) expected += signed_area2(p.loop(l));
  EXPECT_NEAR(total, expected, 1e-5 * std::abs(expected));
}

}  // namespace

TEST(Triangulate, SquareAndDisc) {
  Polygon square;
  square.add_loop(std::vector<glm::vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const TriangulateResult s = triangulate(square);
  ASSERT_TRUE(s.ok()) << s.failure;
  expect_valid(square, s.mesh);
  const Polygon disc = test::disc_polygon({0.3f, 0.2f}, 0.01f, 64);
  const TriangulateResult d = triangulate(disc);
  ASSERT_TRUE(d.ok()) << d.failure;
  expect_valid(disc, d.mesh);
}

TEST(Triangulate, ConcaveShapesAndHolesKeepOnlyTheInside) {
  Rng rng(11, 0);
  for (int i = 0; i < 20; ++i) {
    const Polygon star = test::noisy_star(rng, {0.5f, 0.5f}, 0.01f, 0.04f, 3 + i % 5, 40 + 7 * i, 0.05f);
    const TriangulateResult t = triangulate(star);
    ASSERT_TRUE(t.ok()) << t.failure;
    expect_valid(star, t.mesh);
  }
  const Polygon ring = test::annulus_polygon({0, 0}, 0.5f, 1.0f, 20, 40);
  const TriangulateResult r = triangulate(ring);
  ASSERT_TRUE(r.ok()) << r.failure;
  expect_valid(ring, r.mesh);
  // A clockwise outer loop is as good as a counter-clockwise one.
  Polygon reversed;
  std::vector<glm::vec2> loop = test::disc_polygon({0, 0}, 1.0f, 12).points;
  std::reverse(loop.begin(), loop.end());
  reversed.add_loop(loop);
  EXPECT_TRUE(triangulate(reversed).ok());
}

TEST(Triangulate, InvalidPolygonsFailWithoutThrowing) {
  Polygon bow_tie;
  bow_tie.add_loop(std::vector<glm::vec2>{{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_FALSE(triangulate(bow_tie).ok());
  Polygon duplicate;
  duplicate.add_loop(std::vector<glm::vec2>{{0, 0}, {1, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_FALSE(triangulate(duplicate).ok());
  Polygon two_points;
  two_points.add_loop(std::vector<glm::vec2>{{0, 0}, {1, 0}});
  EXPECT_FALSE(triangulate(two_points).ok());
  EXPECT_FALSE(triangulate(Polygon{}).ok());
  Polygon outside_hole = test::disc_polygon({0, 0}, 1.0f, 16);
  outside_hole.add_loop(test::disc_polygon({5, 0}, 1.0f, 16).points);
  EXPECT_FALSE(triangulate(outside_hole).ok());
}

}  // namespace relievo
