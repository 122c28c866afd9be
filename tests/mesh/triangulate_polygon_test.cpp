// triangulate_polygon: convex fans, ear clipping of concave polygons in any plane and winding, and the
// fallback for polygons that are not simple; then the same through load_mesh on OBJ files.
#include "mesh/triangulate_polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <numeric>
#include <string>

#include "core/rng.h"
#include "helpers.h"
#include "mesh/load.h"
#include "mesh_test_files.h"

namespace relievo {
namespace {

// A planar polygon given in 2D and placed in 3D by an orthonormal frame (origin, u, v): its own normal
// (the side its winding faces) is u × v when the outline is counter-clockwise, −u × v when clockwise.
struct PlacedPolygon {
  std::vector<glm::dvec2> outline;
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  glm::dvec3 normal;
};

double signed_area(const std::vector<glm::dvec2>& outline);

PlacedPolygon place(const std::vector<glm::dvec2>& outline, glm::dvec3 origin, glm::dvec3 u, glm::dvec3 v) {
  PlacedPolygon p;
  p.outline = outline;
  p.normal = (signed_area(outline) < 0.0 ? -1.0 : 1.0) * glm::cross(u, v);
  for (size_t k = 0; k < outline.size(); ++k) {
    p.positions.push_back(glm::vec3(origin + outline[k].x * u + outline[k].y * v));
    p.indices.push_back(uint32_t(k));
  }
  return p;
}

// A random orthonormal frame.
void random_frame(Rng& rng, glm::dvec3* u, glm::dvec3* v) {
  const glm::dvec3 a = glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
  glm::dvec3 b = glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  b = glm::normalize(b - glm::dot(a, b) * a);
  *u = a;
  *v = b;
}

double signed_area(const std::vector<glm::dvec2>& outline) {
  double twice = 0.0;
  for (size_t k = 0; k < outline.size(); ++k) {
    const glm::dvec2 a = outline[k], b = outline[(k + 1) % outline.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return 0.5 * twice;
}

// Even-odd point-in-polygon test in 2D.
bool inside(const std::vector<glm::dvec2>& outline, glm::dvec2 p) {
  bool in = false;
  for (size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const glm::dvec2 a = outline[i], b = outline[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

// The split covers the polygon exactly once: n − 2 triangles, each wound like the polygon (in 3D, along
// its normal), with their areas adding up to the polygon's, and each inside it (its centroid, and the
// midpoints of its edges, which are the diagonals ear clipping chose).
void expect_exact_cover(const PlacedPolygon& p, const std::vector<glm::uvec3>& triangles) {
  ASSERT_EQ(triangles.size(), p.outline.size() - 2);
  double total = 0.0;
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 a(p.positions[t.x]), b(p.positions[t.y]), c(p.positions[t.z]);
    const double area = 0.5 * glm::dot(glm::cross(b - a, c - a), p.normal);
    EXPECT_GT(area, 0.0) << "a triangle is wound against the polygon";
    total += area;
    const glm::dvec2 pa = p.outline[t.x], pb = p.outline[t.y], pc = p.outline[t.z];
    EXPECT_TRUE(inside(p.outline, (pa + pb + pc) / 3.0)) << "a triangle lies outside the polygon";
    for (const auto& [e0, e1] : {std::pair{pa, pb}, {pb, pc}, {pc, pa}}) {
      const glm::dvec2 mid = 0.5 * (e0 + e1);
      const glm::dvec2 nudge = 1e-6 * (pa + pb + pc - 3.0 * mid);  // toward the triangle's inside
      EXPECT_TRUE(inside(p.outline, mid + nudge)) << "a diagonal leaves the polygon";
    }
  }
  EXPECT_NEAR(total, std::abs(signed_area(p.outline)), 1e-4 * std::abs(signed_area(p.outline)));
}

std::vector<glm::dvec2> l_shape() {
  return {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
}

// A star with `points` spikes and random radii: half its corners are reflex.
std::vector<glm::dvec2> random_star(Rng& rng, int points) {
  std::vector<glm::dvec2> outline;
  for (int k = 0; k < 2 * points; ++k) {
    const double angle = glm::two_pi<double>() * (double(k) + rng.uniform(-0.3, 0.3)) / double(2 * points);
    const double radius = k % 2 == 0 ? rng.uniform(1.0, 2.0) : rng.uniform(0.2, 0.7);
    outline.push_back(radius * glm::dvec2(std::cos(angle), std::sin(angle)));
  }
  return outline;
}

// A comb: a spine along the bottom with `teeth` upward teeth, every tooth gap a pair of reflex corners.
std::vector<glm::dvec2> comb(int teeth) {
  std::vector<glm::dvec2> outline = {{0, 0}, {double(2 * teeth - 1), 0}};
  for (int k = teeth - 1; k >= 0; --k) {
    outline.push_back({double(2 * k + 1), 3});
    outline.push_back({double(2 * k), 3});
    if (k > 0) {
      outline.push_back({double(2 * k), 1});
      outline.push_back({double(2 * k - 1), 1});
    }
  }
  return outline;
}

TEST(TriangulatePolygon, ConvexPolygonsKeepTheFanFromTheFirstCorner) {
  std::vector<glm::dvec2> hexagon;
  for (int k = 0; k < 6; ++k)
    hexagon.push_back({std::cos(glm::two_pi<double>() * k / 6), std::sin(glm::two_pi<double>() * k / 6)});
  const PlacedPolygon p = place(hexagon, {1, 2, 3}, {0, 0, 1}, {1, 0, 0});
  std::vector<glm::uvec3> triangles;
  EXPECT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::convex);
  ASSERT_EQ(triangles.size(), 4u);
  for (uint32_t k = 0; k < 4; ++k) EXPECT_EQ(triangles[k], glm::uvec3(0, k + 1, k + 2));
  expect_exact_cover(p, triangles);
}

TEST(TriangulatePolygon, StraightCornersStillCountAsConvex) {
  // A square with a corner in the middle of its bottom edge.
  const PlacedPolygon p = place({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  std::vector<glm::uvec3> triangles;
  EXPECT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::convex);
  EXPECT_EQ(triangles.size(), 3u);
}

TEST(TriangulatePolygon, ConcaveLShapeIsCoveredExactlyInBothWindings) {
  std::vector<glm::dvec2> shape = l_shape();
  for (int winding = 0; winding < 2; ++winding) {
    const PlacedPolygon p = place(shape, {0.5, -1, 2}, {0.6, 0.8, 0}, {0, 0, -1});
    std::vector<glm::uvec3> triangles;
    EXPECT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::concave);
    // The fan from corner 0 would cover the notch: its triangle (0, 3, 4) or (0, 2, 3) pokes outside.
    expect_exact_cover(p, triangles);
    std::reverse(shape.begin(), shape.end());
  }
}

TEST(TriangulatePolygon, RandomStarsInRandomPlanesAreCoveredExactly) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    glm::dvec3 u, v;
    random_frame(rng, &u, &v);
    std::vector<glm::dvec2> star = random_star(rng, 3 + int(rng.below(18)));
    if (trial % 2 == 1) std::reverse(star.begin(), star.end());
    const glm::dvec3 origin(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const PlacedPolygon p = place(star, origin, u, v);
    std::vector<glm::uvec3> triangles;
    ASSERT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::concave) << trial;
    expect_exact_cover(p, triangles);
    if (HasFailure()) FAIL() << "trial " << trial;
  }
}

TEST(TriangulatePolygon, CombWithManyReflexCornersIsCoveredExactly) {
  const PlacedPolygon p = place(comb(40), {0, 0, 0}, {0, 1, 0}, {0, 0, 1});
  std::vector<glm::uvec3> triangles;
  EXPECT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::concave);
  expect_exact_cover(p, triangles);
}

TEST(TriangulatePolygon, RepeatedCornersDoNotStopEarClipping) {
  // An L-shape whose inner corner is listed twice (a zero-length edge, as some exporters write).
  const PlacedPolygon p =
      place({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 1}, {1, 3}, {0, 3}}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  std::vector<glm::uvec3> triangles;
  EXPECT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::concave);
  ASSERT_EQ(triangles.size(), 4u);  // the repeated corner adds none
  double area = 0.0;
  for (const glm::uvec3& t : triangles) {
    EXPECT_NE(t.x, 4u);
    EXPECT_NE(t.y, 4u);
    EXPECT_NE(t.z, 4u);
    const glm::dvec3 a(p.positions[t.x]), b(p.positions[t.y]), c(p.positions[t.z]);
    const double z = 0.5 * glm::cross(b - a, c - a).z;
    EXPECT_GT(z, 0.0);
    area += z;
  }
  EXPECT_NEAR(area, 5.0, 1e-9);
  // The same corner repeated at the end, after the last: the wrap-around is a zero-length edge too.
  const PlacedPolygon q =
      place({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}, {0, 0}}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  triangles.clear();
  EXPECT_EQ(triangulate_polygon(q.positions, q.indices, triangles), PolygonShape::concave);
  EXPECT_EQ(triangles.size(), 4u);
}

TEST(TriangulatePolygon, PolygonsThatAreNotSimpleGetTheFan) {
  const std::vector<std::vector<glm::dvec2>> shapes = {
      {{0, 0}, {2, 0}, {0, 1}, {2, 2}},                                      // crossing edges
      {{0, 0}, {3, 0}, {3, 1}, {1, -1}, {1, 2}, {0, 2}},                     // an edge through the far side
      {{0, 0}, {1, 0}, {2, 0}, {3, 0}},                                      // no area
      {{1, 0}, {-0.81, 0.59}, {0.31, -0.95}, {0.31, 0.95}, {-0.81, -0.59}},  // pentagram
  };
  for (const auto& shape : shapes) {
    const PlacedPolygon p = place(shape, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    std::vector<glm::uvec3> triangles;
    EXPECT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::not_simple);
    ASSERT_EQ(triangles.size(), shape.size() - 2);
    for (uint32_t k = 0; k < triangles.size(); ++k) EXPECT_EQ(triangles[k], glm::uvec3(0, k + 1, k + 2));
  }
}

std::string obj_of(const std::vector<glm::dvec2>& outline) {
  std::string text;
  for (const glm::dvec2& p : outline)
    text += "v " + std::to_string(p.x) + ' ' + std::to_string(p.y) + " 0 1 0 0\n";
  text += "f";
  for (size_t k = 0; k < outline.size(); ++k) {
    text += ' ';
    text += std::to_string(k + 1);
  }
  text += '\n';
  return text;
}

TEST(TriangulatePolygon, LoadedConcaveObjFaceCoversItsArea) {
  const auto dir = test::output_dir("triangulate_obj");
  const std::vector<glm::dvec2> shape = comb(5);
  const LoadedMesh loaded = load_mesh(test::write_text(dir / "comb.obj", obj_of(shape)));
  EXPECT_EQ(loaded.report.polygons_triangulated, 1u);
  EXPECT_EQ(loaded.report.polygons_concave, 1u);
  EXPECT_EQ(loaded.report.polygons_not_simple, 0u);
  EXPECT_TRUE(loaded.report.warnings.empty());
  ASSERT_EQ(loaded.report.faces, shape.size() - 2);
  double area = 0.0;
  for (const glm::uvec3& t : loaded.mesh.triangles) {
    const glm::vec3 a = loaded.mesh.positions[t.x], b = loaded.mesh.positions[t.y],
                    c = loaded.mesh.positions[t.z];
    const float z = glm::cross(b - a, c - a).z;
    EXPECT_GT(z, 0.0f);  // counter-clockwise, as the face is
    area += 0.5 * double(z);
  }
  EXPECT_NEAR(area, signed_area(shape), 1e-4);
  for (const glm::vec3& n : loaded.mesh.normals) EXPECT_NEAR(n.z, 1.0f, 1e-5f);
}

// A saw blade: a base below the x axis and `teeth` spikes above it; simple, with 3 teeth + 2 corners.
std::vector<glm::dvec2> saw(int teeth) {
  std::vector<glm::dvec2> outline = {{0, -1}, {2.0 * teeth, -1}};
  for (int i = teeth - 1; i >= 0; --i)
    outline.insert(outline.end(), {{2.0 * i + 2, 0}, {2.0 * i + 1.5, 10}, {2.0 * i + 1, 0}});
  return outline;
}

TEST(TriangulatePolygon, ConvexPolygonAboveTheSplitLimitIsFanned) {
  // 8,192 corners: twice the non-convex limit, and still few enough that single-precision corners on
  // a circle keep every turn counter-clockwise.
  const int n = 8192;
  std::vector<glm::dvec2> circle;
  for (int k = 0; k < n; ++k)
    circle.emplace_back(std::cos(k * 2.0 * glm::pi<double>() / n), std::sin(k * 2.0 * glm::pi<double>() / n));
  const PlacedPolygon p = place(circle, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  std::vector<glm::uvec3> triangles;
  EXPECT_EQ(triangulate_polygon(p.positions, p.indices, triangles), PolygonShape::convex);
  EXPECT_EQ(triangles.size(), size_t(n - 2));
}

TEST(TriangulatePolygon, NonConvexPolygonsAreSplitUpToTheCornerLimit) {
  const PlacedPolygon small = place(saw(1364), {0, 0, 0}, {1, 0, 0}, {0, 1, 0});  // 4,094 corners
  std::vector<glm::uvec3> triangles;
  ASSERT_LE(small.indices.size(), kMaxSplitCorners);
  EXPECT_EQ(triangulate_polygon(small.positions, small.indices, triangles), PolygonShape::concave);
  EXPECT_EQ(triangles.size(), small.indices.size() - 2);
  const PlacedPolygon large = place(saw(1366), {0, 0, 0}, {1, 0, 0}, {0, 1, 0});  // 4,100 corners
  triangles.clear();
  EXPECT_EQ(triangulate_polygon(large.positions, large.indices, triangles), PolygonShape::too_large);
  EXPECT_TRUE(triangles.empty());
}

TEST(TriangulatePolygon, LoadedSelfIntersectingFaceIsWarnedAbout) {
  const auto dir = test::output_dir("triangulate_obj_crossing");
  const LoadedMesh loaded =
      load_mesh(test::write_text(dir / "bow.obj", obj_of({{0, 0}, {3, 0}, {3, 1}, {1, -1}, {1, 2}, {0, 2}})));
  EXPECT_EQ(loaded.report.polygons_not_simple, 1u);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_NE(loaded.report.warnings[0].find("crossing edges"), std::string::npos) << loaded.report.warnings[0];
}

}  // namespace
}  // namespace relievo
