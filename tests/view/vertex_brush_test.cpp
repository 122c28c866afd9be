#include "view/vertex_brush.h"

#include <gtest/gtest.h>

#include "helpers.h"
#include "view/mesh_pick.h"
#include "view/vertex_painter.h"

namespace relievo::view {
namespace {

Mesh red_sphere(float red) {
  Mesh m = test::make_sphere(1.0f, 16, 32);
  for (glm::vec4& c : m.colors) c = glm::vec4(red, 0.2f, 0.3f, 1.0f);
  return m;
}

TEST(MeshPick, HitsTheNearSideOfASphere) {
  const Mesh sphere = test::make_sphere(1.0f, 32, 64);
  const auto hit = pick_mesh(sphere, Ray{{0, 0, 5}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->position.z, 1.0f, 0.01f);
  EXPECT_NEAR(hit->distance, 4.0f, 0.01f);
  EXPECT_NEAR(hit->barycentric.x + hit->barycentric.y + hit->barycentric.z, 1.0f, 1e-5f);
  EXPECT_FALSE(pick_mesh(sphere, Ray{{0, 0, 5}, {0, 0, 1}})) << "pointing away";
  EXPECT_FALSE(pick_mesh(sphere, Ray{{3, 0, 5}, {0, 0, -1}})) << "passing beside";
}

TEST(VertexBrush, AddRaisesRedOnlyInsideTheRadiusWithFalloff) {
  Mesh m = red_sphere(0.0f);
  const VertexNeighbours n = vertex_neighbours(m);
  const BrushSettings brush{0.5f, 0.8f, BrushMode::add};
  const glm::vec3 centre(0, 0, 1);
  const size_t changed = paint_dab(&m, centre, glm::vec3(0, 0, -1), brush, 1.0f, n);
  EXPECT_GT(changed, 0u);
  float nearest = 0.0f, farther = 0.0f;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const float d = glm::distance(m.positions[v], centre);
    if (d >= 0.5f) {
      EXPECT_EQ(m.colors[v].r, 0.0f) << "outside the brush";
    }
    if (d < 0.1f) nearest = std::max(nearest, m.colors[v].r);
    if (d > 0.35f && d < 0.45f) farther = std::max(farther, m.colors[v].r);
    EXPECT_EQ(m.colors[v].g, 0.2f) << "only red is painted";
  }
  EXPECT_GT(nearest, farther) << "falloff toward the rim";
  EXPECT_LE(nearest, 0.8f + 1e-6f);
}

TEST(VertexBrush, EraseLowersAndRepeatedDabsConverge) {
  Mesh m = red_sphere(1.0f);
  const VertexNeighbours n = vertex_neighbours(m);
  const BrushSettings erase{0.4f, 0.5f, BrushMode::erase};
  for (int i = 0; i < 40; ++i) paint_dab(&m, {0, 0, 1}, {}, erase, 1.0f, n);
  float top = 1.0f;
  for (size_t v = 0; v < m.positions.size(); ++v)
    if (glm::distance(m.positions[v], glm::vec3(0, 0, 1)) < 0.05f) top = std::min(top, m.colors[v].r);
  EXPECT_LT(top, 1e-3f);
  for (const glm::vec4& c : m.colors) EXPECT_GE(c.r, 0.0f);
}

TEST(VertexBrush, SmoothEvensOutAStep) {
  Mesh m = test::make_sphere(1.0f, 16, 32, true);  // red 1 on +x, 0 on -x
  const VertexNeighbours n = vertex_neighbours(m);
  // Dirichlet energy of the red channel over the edges: smoothing lowers it.
  const auto energy = [&] {
    double sum = 0.0;
    for (size_t v = 0; v < m.positions.size(); ++v)
      for (uint32_t k = n.offsets[v]; k < n.offsets[v + 1]; ++k) {
        const double d = m.colors[v].r - m.colors[n.neighbours[k]].r;
        sum += d * d;
      }
    return sum;
  };
  const double before = energy();
  for (int i = 0; i < 3; ++i)
    paint_dab(&m, {0, 0, 1}, {}, BrushSettings{0.6f, 0.5f, BrushMode::smooth}, 1.0f, n);
  EXPECT_LT(energy(), before - 5.0) << "the brush covers a part of the seam";
  for (const glm::vec4& c : m.colors) {
    EXPECT_GE(c.r, 0.0f);
    EXPECT_LE(c.r, 1.0f);
  }
}

TEST(VertexBrush, BackFacingVerticesAreSpared) {
  Mesh m = red_sphere(0.0f);
  const VertexNeighbours n = vertex_neighbours(m);
  // A huge brush seen from +z paints the front, never the back (-z) side.
  paint_dab(&m, {0, 0, 1}, {0, 0, -1}, BrushSettings{3.0f, 1.0f, BrushMode::add}, 1.0f, n);
  for (size_t v = 0; v < m.positions.size(); ++v) {
    if (m.positions[v].z < -0.5f) {
      EXPECT_EQ(m.colors[v].r, 0.0f);
    }
    if (m.positions[v].z > 0.5f) {
      EXPECT_GT(m.colors[v].r, 0.0f);
    }
  }
}

TEST(VertexPainter, PaintsWhereTheRayHits) {
  Mesh m = red_sphere(0.0f);
  VertexPainter painter;
  painter.set_mesh(m);
  EXPECT_FALSE(painter.dab(&m, Ray{{5, 5, 5}, {0, 0, -1}}, {}));
  ASSERT_TRUE(painter.dab(&m, Ray{{0, 0, 5}, {0, 0, -1}}, BrushSettings{0.3f, 1.0f, BrushMode::add}));
  for (size_t v = 0; v < m.positions.size(); ++v)
    if (m.colors[v].r > 0.0f) {
      EXPECT_GT(m.positions[v].z, 0.6f);
    }
}

}  // namespace
}  // namespace relievo::view
