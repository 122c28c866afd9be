// principal_curvatures / principal_directions / mean_curvature on shapes with known curvature.
#include "mesh/curvature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.h"
#include "mesh/load.h"
#include "mesh_shapes.h"

namespace relievo {
namespace {

TEST(Curvature, CylinderDirectionsGoAroundTheCircumference) {
  const Mesh cylinder = test::make_cylinder(1.0f, 4.0f, 24, 48);
  const PrincipalCurvatures c = principal_curvatures(cylinder);
  const float tolerance = std::cos(5.0f * std::numbers::pi_v<float> / 180.0f);
  size_t checked = 0;
  for (size_t v = 0; v < cylinder.vertex_count(); ++v) {
    const glm::vec3 p = cylinder.positions[v];
    if (std::abs(p.z) > 1.5f) continue;  // away from the open ends, where the two-ring is one-sided
    const glm::vec3 around = glm::normalize(glm::vec3(-p.y, p.x, 0.0f));
    EXPECT_GT(std::abs(glm::dot(c.max_direction[v], around)), tolerance) << v;
    EXPECT_NEAR(c.max_curvature[v], 1.0f, 0.05f) << v;  // 1 / radius, convex
    EXPECT_NEAR(c.min_curvature[v], 0.0f, 0.05f) << v;
    EXPECT_NEAR(std::abs(glm::dot(c.min_direction[v], glm::vec3(0, 0, 1))), 1.0f, 1e-3f) << v;
    ++checked;
  }
  EXPECT_GT(checked, 500u);
  EXPECT_EQ(principal_directions(cylinder), c.max_direction);
}

TEST(Curvature, SphereIsUniformlyConvex) {
  const Mesh sphere = test::make_sphere(2.0f, 32, 64);
  const PrincipalCurvatures c = principal_curvatures(sphere);
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    EXPECT_NEAR(c.max_curvature[v], 0.5f, 0.03f) << v;
    EXPECT_NEAR(c.min_curvature[v], 0.5f, 0.03f) << v;
    EXPECT_NEAR(glm::length(c.max_direction[v]), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(c.max_direction[v], sphere.normals[v]), 0.0f, 1e-5f);  // tangent
    EXPECT_NEAR(glm::dot(c.max_direction[v], c.min_direction[v]), 0.0f, 1e-5f);
  }
  EXPECT_EQ(c.fallback_vertices, 0u);
}

TEST(Curvature, InwardNormalsFlipTheSign) {
  Mesh sphere = test::make_sphere(1.0f, 16, 32);
  for (glm::vec3& n : sphere.normals) n = -n;
  for (float h : mean_curvature(sphere)) EXPECT_LT(h, -0.9f);
}

TEST(Curvature, CubeEdgesAreMoreCurvedThanFaces) {
  const Mesh cube = test::make_grid_cube(8);
  for (size_t v = 0; v < cube.vertex_count(); ++v)
    ASSERT_GT(glm::dot(cube.normals[v], cube.positions[v]), 0.0f);
  const std::vector<float> mean = mean_curvature(cube);
  double edge_sum = 0.0, face_sum = 0.0;
  size_t edges = 0, faces = 0;
  for (size_t v = 0; v < cube.vertex_count(); ++v) {
    const test::CubeSpot spot = test::cube_spot(cube.positions[v], 8);
    if (spot == test::CubeSpot::edge) edge_sum += mean[v], ++edges;
    if (spot != test::CubeSpot::face) continue;
    EXPECT_NEAR(mean[v], 0.0f, 1e-4f);
    face_sum += mean[v];
    ++faces;
  }
  ASSERT_GT(edges, 0u);
  ASSERT_GT(faces, 0u);
  EXPECT_GT(edge_sum / double(edges), 1.0);  // the edges bend sharply (convex)
  EXPECT_LT(std::abs(face_sum / double(faces)), 1e-4);
}

TEST(Curvature, DirectionsOnARealModelAreUnitAndTangent) {
  const auto dir = test::shared_models_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/models is absent; the real-world model tests need it";
  const Mesh spot = load_mesh(dir / "spot.obj").mesh;
  const std::vector<glm::vec3> directions = principal_directions(spot);
  ASSERT_EQ(directions.size(), spot.vertex_count());
  for (size_t v = 0; v < spot.vertex_count(); ++v) {
    ASSERT_NEAR(glm::length(directions[v]), 1.0f, 1e-4f) << v;
    ASSERT_NEAR(glm::dot(directions[v], spot.normals[v]), 0.0f, 1e-4f) << v;
  }
}

TEST(Curvature, Deterministic) {
  const Mesh sphere = test::make_sphere(1.0f, 12, 24);
  const PrincipalCurvatures a = principal_curvatures(sphere), b = principal_curvatures(sphere);
  EXPECT_EQ(a.max_curvature, b.max_curvature);
  EXPECT_EQ(a.max_direction, b.max_direction);
}

}  // namespace
}  // namespace relievo
