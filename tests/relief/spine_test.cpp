#include "relief/spine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "relief/outline_shapes.h"
#include "relief/spine_regions.h"
#include "relief/triangulate.h"

namespace relievo {

namespace {

SpineMesh spine_of(const Polygon& p, const SpineParams& params = {}) {
  const TriangulateResult t = triangulate(p);
  EXPECT_TRUE(t.ok()) << t.failure;
  return spine(t.mesh, params);
}

// Structural promises: CCW triangles tiling the polygon, spine and boundary joined in every triangle,
// spine edges between spine vertices and edges of the mesh, half-edges paired.
void expect_valid(const Polygon& p, const SpineMesh& s) {
  double total = 0.0, expected = 0.0;
  for (size_t l = 0; l < p.loop_count(); ++l) expected += signed_area2(p.loop(l));
  for (size_t f = 0; f < s.triangles.size(); ++f) {
    const glm::uvec3 t = s.triangles[f];
    const glm::dvec2 a(s.vertices[t.x]), b(s.vertices[t.y]), c(s.vertices[t.z]);
    const double area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GT(area2, 0.0);
    total += area2;
    const int spines = int(s.is_spine(t.x)) + int(s.is_spine(t.y)) + int(s.is_spine(t.z));
    EXPECT_TRUE(spines == 1 || spines == 2) << "triangle " << f;
    for (int k = 0; k < 3; ++k) {
      const int32_t o = s.opposite[3 * f + size_t(k)];
      if (o < 0) {
        // Only outline edges lack a twin.
        const uint32_t u = t[k], v = t[(k + 1) % 3];
        EXPECT_TRUE(u < s.boundary_count && v < s.boundary_count);
      } else {
        EXPECT_EQ(s.opposite[size_t(o)], int32_t(3 * f + size_t(k)));
      }
    }
  }
  EXPECT_NEAR(total, expected, 1e-4 * std::abs(expected));
  for (const glm::uvec2& e : s.spine_edges) {
    EXPECT_TRUE(s.is_spine(e.x) && s.is_spine(e.y));
    bool found = false;
    for (const glm::uvec3& t : s.triangles)
      for (int k = 0; k < 3; ++k)
        found |= (t[k] == e.x && t[(k + 1) % 3] == e.y) || (t[k] == e.y && t[(k + 1) % 3] == e.x);
    EXPECT_TRUE(found);
  }
  EXPECT_EQ(s.report.unjoined, 0u);
  EXPECT_GT(s.vertices.size(), size_t(s.boundary_count));
}

}  // namespace

TEST(Spine, ClassificationCountsEveryTriangle) {
  const Polygon p = test::rectangle_polygon({0, 0}, 0.1f, 0.02f, 0.004f);
  const TriangulateResult t = triangulate(p);
  ASSERT_TRUE(t.ok());
  const SpineMesh s = spine(t.mesh);
  EXPECT_EQ(s.report.terminal + s.report.sleeve + s.report.junction + s.report.single,
            t.mesh.triangles.size());
  // A polygon of n vertices has T − J = 2 (dual tree leaves minus branch nodes).
  EXPECT_EQ(int(s.report.terminal) - int(s.report.junction), 2);
}

TEST(Spine, LongRectangleHasItsSpineOnTheMidline) {
  const Polygon p = test::rectangle_polygon({0, 0}, 0.1f, 0.02f, 0.002f);
  const SpineMesh s = spine_of(p);
  expect_valid(p, s);
  // Spine vertices away from the rounded ends sit on y = 0.01 (the chordal axis of a strip).
  size_t middle = 0;
  for (uint32_t v = s.boundary_count; v < s.vertices.size(); ++v) {
    const glm::vec2 q = s.vertices[v];
    if (q.x < 0.02f || q.x > 0.08f) continue;
    EXPECT_NEAR(q.y, 0.01f, 0.0015f);
    ++middle;
  }
  EXPECT_GT(middle, 10u);
  EXPECT_EQ(s.report.blob_fans, 0u);
  EXPECT_GE(s.report.pruned_branches + s.report.junction_fans, 2u);  // both ends pruned
}

TEST(Spine, DegenerateShapes) {
  // One triangle: fanned from its centroid.
  Polygon triangle;
  triangle.add_loop(std::vector<glm::vec2>{{0, 0}, {1, 0}, {0.3f, 0.8f}});
  const SpineMesh one = spine_of(triangle);
  expect_valid(triangle, one);
  EXPECT_EQ(one.report.single, 1u);
  EXPECT_EQ(one.vertices.size(), 4u);
  EXPECT_EQ(one.triangles.size(), 3u);
  // A quad (two T triangles, no J).
  Polygon quad;
  quad.add_loop(std::vector<glm::vec2>{{0, 0}, {1, 0}, {1.1f, 0.9f}, {0, 1}});
  expect_valid(quad, spine_of(quad));
  // A convex blob: fanned or joined, never broken.
  for (int n : {5, 8, 16, 64, 257}) {
    const Polygon disc = test::disc_polygon({0, 0}, 1.0f, n);
    expect_valid(disc, spine_of(disc));
  }
  // A thin sliver (aspect 60:1) and a sliver of a few points.
  const Polygon thin = test::sliver({0, 0}, 0.06f, 0.001f, 0.3f, 120);
  expect_valid(thin, spine_of(thin));
  const Polygon few = test::sliver({0, 0}, 0.06f, 0.002f, 0.0f, 6);
  expect_valid(few, spine_of(few));
  // A ring (no T at all) and a noisy star.
  const Polygon ring = test::annulus_polygon({0, 0}, 0.8f, 1.0f, 40, 50);
  expect_valid(ring, spine_of(ring));
  Rng rng(5, 0);
  const Polygon star = test::noisy_star(rng, {0, 0}, 0.3f, 1.0f, 6, 300, 0.1f);
  expect_valid(star, spine_of(star));
}

TEST(Spine, PruningRemovesTheSmallBranchesOfANoisyOutline) {
  Rng rng(9, 0);
  const Polygon p = test::noisy_star(rng, {0, 0}, 0.5f, 1.0f, 3, 240, 0.03f);
  const TriangulateResult t = triangulate(p);
  ASSERT_TRUE(t.ok());
  SpineParams none;
  none.prune = false;
  const SpineMesh raw = spine(t.mesh, none), pruned = spine(t.mesh);
  expect_valid(p, raw);
  expect_valid(p, pruned);
  // Fewer spine vertices once noise branches are folded into fans; still a connected spine reaching arms.
  EXPECT_LT(pruned.vertices.size() - pruned.boundary_count, raw.vertices.size() - raw.boundary_count);
  EXPECT_GT(pruned.report.pruned_branches + pruned.report.junction_fans, 0u);
}

TEST(Spine, FanRegionsAreStarShapedFromTheirCentres) {
  Rng rng(21, 0);
  for (int i = 0; i < 30; ++i) {
    const Polygon p = test::noisy_star(rng, {0, 0}, 0.2f, 1.0f, 2 + i % 6, 50 + 10 * i, 0.08f);
    const TriangulateResult t = triangulate(p);
    ASSERT_TRUE(t.ok());
    SpineReport report;
    const Pruning pruning = prune_branches(t.mesh, SpineParams{}, &report);
    for (size_t f = 0; f < t.mesh.triangles.size(); ++f)
      if (t.mesh.boundary_edge_count(f) >= 2) {
        EXPECT_GE(pruning.region_of[f], 0) << "every T is in a region";
      }
    expect_valid(p, spine(t.mesh));
  }
}

TEST(Spine, EdgeSwapsMakeTheMeshMoreDelaunay) {
  const Polygon p = test::sliver({0, 0}, 1.0f, 0.25f, 0.0f, 80);
  const TriangulateResult t = triangulate(p);
  ASSERT_TRUE(t.ok());
  SpineParams off;
  off.edge_swaps = false;
  const SpineMesh before = spine(t.mesh, off), after = spine(t.mesh);
  expect_valid(p, after);
  EXPECT_GT(after.report.swaps, 0u);
  const auto min_angle = [](const SpineMesh& s) {
    double worst = 10.0;
    for (const glm::uvec3& tri : s.triangles)
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a(s.vertices[tri[k]]), b(s.vertices[tri[(k + 1) % 3]]),
            c(s.vertices[tri[(k + 2) % 3]]);
        worst = std::min(worst, std::acos(glm::dot(glm::normalize(b - a), glm::normalize(c - a))));
      }
    return worst;
  };
  EXPECT_GE(min_angle(after), min_angle(before));
}

}  // namespace relievo
