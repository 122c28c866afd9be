#include "relief/inflate.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/normals.h"
#include "relief/build_meshes.h"
#include "relief/mesh_checks.h"
#include "relief/outline_shapes.h"
#include "relief/style.h"
#include "relief/triangulate.h"

namespace relievo {

namespace {

SpineMesh spine_of(const Polygon& p) {
  const TriangulateResult t = triangulate(p);
  EXPECT_TRUE(t.ok()) << t.failure;
  return spine(t.mesh);
}

float max_height(const StrokeMesh& m) {
  float h = 0.0f;
  for (const glm::vec3& p : m.positions) h = std::max(h, p.z);
  return h;
}

}  // namespace

TEST(Inflate, DiscOfRadiusRRisesToRatioTimesR) {
  for (float radius : {0.004f, 0.02f, 0.1f}) {
    for (int n : {24, 64, 200}) {
      const Polygon disc = test::disc_polygon({0.5f, 0.3f}, radius, n);
      InflateParams params;
      params.height_ratio = 0.7f;
      const InflateResult r = inflate(spine_of(disc), {}, glm::vec3(0.5f), params);
      const MeshCheck check = check_stroke_mesh(r.mesh, &disc);
      EXPECT_TRUE(check.ok()) << check.failure;
      EXPECT_NEAR(max_height(r.mesh), 0.7f * radius, 0.15f * 0.7f * radius) << "R " << radius << " n " << n;
      EXPECT_FLOAT_EQ(r.report.height_max, max_height(r.mesh));
    }
  }
}

TEST(Inflate, ReliefStylesStandAboutFiftyTimesHigherThanOil) {
  const Polygon disc = test::disc_polygon({0.5f, 0.5f}, 0.01f, 48);
  const auto height_for = [&](Style style) {
    ReliefParams params;
    params.inflate.height_ratio = height_ratio(style);
    StrokeMesh mesh;
    std::string reason;
    EXPECT_TRUE(mesh_polygon(disc, {}, glm::vec3(0.5f), params, &mesh, &reason)) << reason;
    return max_height(mesh);
  };
  const float oil = height_for(Style::oil);
  for (Style s : {Style::clay, Style::bronze, Style::stone}) EXPECT_NEAR(height_for(s) / oil, 50.0f, 10.0f);
}

TEST(Inflate, EachSpineToBoundaryEdgeGetsItsProfilePoints) {
  const Polygon p = test::rectangle_polygon({0, 0}, 0.05f, 0.01f, 0.002f);
  const SpineMesh s = spine_of(p);
  size_t chains = 0;
  for (size_t he = 0; he < s.opposite.size(); ++he) {
    const uint32_t u = s.triangles[he / 3][he % 3], v = s.triangles[he / 3][(he % 3 + 1) % 3];
    if (s.is_spine(u) != s.is_spine(v) && (s.opposite[he] < 0 || s.opposite[he] > int32_t(he))) ++chains;
  }
  for (int n : {0, 1, 5, 9}) {
    InflateParams params;
    params.profile_samples = n;
    const InflateResult r = inflate(s, {}, glm::vec3(0.5f), params);
    EXPECT_EQ(r.mesh.positions.size(), s.vertices.size() + chains * size_t(n));
    EXPECT_EQ(r.mesh.triangles.size(), s.triangles.size() * size_t(2 * n + 1));
    const MeshCheck check = check_stroke_mesh(r.mesh, &p);
    EXPECT_TRUE(check.ok()) << check.failure;
  }
}

TEST(Inflate, ProfileIsAQuarterEllipse) {
  // On a disc fanned from one centre, every profile point satisfies (r/R)² + (z/h)² = 1 along its edge.
  const Polygon disc = test::disc_polygon({0, 0}, 1.0f, 7);
  const SpineMesh s = spine_of(disc);
  ASSERT_EQ(s.vertices.size(), 8u);  // one fan centre
  InflateParams params;
  params.height_ratio = 1.0f;
  const InflateResult r = inflate(s, {}, glm::vec3(0.5f), params);
  const glm::vec3 top = r.mesh.positions[7];
  for (size_t v = 8; v < r.mesh.positions.size(); ++v) {
    const glm::vec3 q = r.mesh.positions[v];
    // The boundary vertex this point's edge runs to: the one its xy points at from the centre.
    float best = 1e9f, reach = 0.0f;
    for (uint32_t b = 0; b < 7; ++b) {
      const glm::vec2 d = disc.points[b] - glm::vec2(top);
      const glm::vec2 e = glm::vec2(q) - glm::vec2(top);
      const float off = std::abs(d.x * e.y - d.y * e.x) / glm::length(d);
      if (off < best) best = off, reach = glm::length(d);
    }
    const float t = glm::distance(glm::vec2(q), glm::vec2(top)) / reach;
    EXPECT_NEAR(q.z, top.z * std::sqrt(1.0f - t * t), 1e-4f);
  }
}

TEST(Inflate, VerticesTakeTheColourOfTheStrokeUnderThem) {
  // Two footprints side by side, red on the left, blue on the right.
  Footprint left, right;
  left.center = {0.02f, 0.02f};
  right.center = {0.06f, 0.02f};
  for (Footprint* f : {&left, &right}) f->half_length = 0.02f, f->half_width = 0.01f;
  left.color = {1, 0, 0};
  right.color = {0, 0, 1};
  const Polygon p = test::rectangle_polygon({0.0f, 0.01f}, 0.08f, 0.02f, 0.002f);
  const std::vector<Footprint> footprints{left, right};
  const InflateResult r = inflate(spine_of(p), footprints, glm::vec3(0.5f));
  for (size_t v = 0; v < r.mesh.positions.size(); ++v) {
    const float x = r.mesh.positions[v].x;
    if (x < 0.035f) {
      EXPECT_EQ(r.mesh.colors[v], left.color);
    }
    if (x > 0.045f) {
      EXPECT_EQ(r.mesh.colors[v], right.color);
    }
  }
  const InflateResult plain = inflate(spine_of(p), {}, glm::vec3(0.25f));
  for (const glm::vec3& c : plain.mesh.colors) EXPECT_EQ(c, glm::vec3(0.25f));
}

TEST(Inflate, PoissonProfileMakesADiscAHemisphere) {
  const float radius = 0.03f;
  const Polygon disc = test::disc_polygon({0.5f, 0.5f}, radius, 80);
  InflateParams params;
  params.height_ratio = 1.0f;
  params.profile = Profile::poisson;
  const InflateResult r = inflate(spine_of(disc), {}, glm::vec3(0.5f), params);
  EXPECT_GT(r.report.poisson_iterations, 0u);
  const MeshCheck check = check_stroke_mesh(r.mesh, &disc);
  EXPECT_TRUE(check.ok()) << check.failure;
  EXPECT_NEAR(max_height(r.mesh), radius, 0.08f * radius);
  // Every vertex near the sphere of radius R about the disc centre.
  for (const glm::vec3& q : r.mesh.positions) {
    const float rho = glm::distance(glm::vec2(q), glm::vec2(0.5f));
    EXPECT_NEAR(q.z, std::sqrt(std::max(0.0f, radius * radius - rho * rho)), 0.12f * radius);
  }
}

TEST(Inflate, NoSpineVertexIsLowerThanBothItsSpineNeighbours) {
  Rng rng(13, 0);
  for (int i = 0; i < 20; ++i) {
    const Polygon p = test::noisy_star(rng, {0, 0}, 0.01f, 0.03f, 2 + i % 5, 60 + 20 * i, 0.1f);
    const InflateResult r = inflate(spine_of(p), {}, glm::vec3(0.5f));
    const MeshCheck check = check_stroke_mesh(r.mesh, &p);
    EXPECT_EQ(check.spine_dips, 0u);
    EXPECT_TRUE(check.ok()) << check.failure;
  }
}

// The stroke meshes' single-precision normals agree with the double-precision ones of loaded models.
TEST(Inflate, NormalsMatchTheDoublePrecisionAngleWeightedSum) {
  Rng rng(5, 0);
  for (int i = 0; i < 6; ++i) {
    const Polygon p = test::noisy_star(rng, {0.5f, 0.5f}, 0.01f, 0.04f, 3 + i, 61 + 13 * i, 0.1f);
    const StrokeMesh mesh = inflate(spine(triangulate(p).mesh), {}, glm::vec3(0.5f)).mesh;
    const std::vector<glm::vec3> exact = vertex_normals(mesh.positions, mesh.triangles);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (size_t v = 0; v < exact.size(); ++v) {
      EXPECT_NEAR(glm::length(mesh.normals[v]), 1.0f, 1e-5f) << v;
      EXPECT_GT(glm::dot(mesh.normals[v], exact[v]), 1.0f - 1e-4f) << v;
    }
  }
}

}  // namespace relievo
