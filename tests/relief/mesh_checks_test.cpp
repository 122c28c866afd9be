#include "relief/mesh_checks.h"

#include <gtest/gtest.h>

#include "relief/build_meshes.h"
#include "relief/outline_shapes.h"

namespace relievo {

namespace {

StrokeMesh good_mesh(const Polygon& p) {
  StrokeMesh mesh;
  std::string reason;
  EXPECT_TRUE(mesh_polygon(p, {}, glm::vec3(0.5f), ReliefParams{}, &mesh, &reason)) << reason;
  return mesh;
}

}  // namespace

// The checks must be able to fail: each broken mesh is caught by the property it breaks.
TEST(MeshChecks, AcceptAGoodMeshAndCatchEachBrokenProperty) {
  const Polygon p = test::disc_polygon({0.5f, 0.5f}, 0.02f, 40);
  const StrokeMesh good = good_mesh(p);
  ASSERT_TRUE(check_stroke_mesh(good, &p).ok()) << check_stroke_mesh(good, &p).failure;
  EXPECT_EQ(check_stroke_mesh(good, &p).euler, 1);

  StrokeMesh flipped = good;
  for (glm::uvec3& t : flipped.triangles) std::swap(t.y, t.z);
  EXPECT_FALSE(check_stroke_mesh(flipped, &p).ok());

  StrokeMesh lifted = good;
  for (size_t v = 0; v < lifted.positions.size(); ++v)
    if (lifted.boundary[v]) lifted.positions[v].z = 1e-4f;
  EXPECT_FALSE(check_stroke_mesh(lifted, &p).boundary_on_canvas);

  StrokeMesh sunk = good;
  for (size_t v = 0; v < sunk.positions.size(); ++v)
    if (!sunk.boundary[v]) sunk.positions[v].z = -1e-4f;
  EXPECT_FALSE(check_stroke_mesh(sunk, &p).heights_nonnegative);

  StrokeMesh holed = good;  // remove one interior triangle: a second boundary loop, Euler 0
  holed.triangles.erase(holed.triangles.begin() + long(holed.triangles.size() / 2));
  const MeshCheck h = check_stroke_mesh(holed, &p);
  EXPECT_FALSE(h.ok());
  EXPECT_NE(h.euler, 1);

  StrokeMesh doubled = good;  // a duplicated triangle: an edge with three faces
  doubled.triangles.push_back(doubled.triangles[0]);
  EXPECT_FALSE(check_stroke_mesh(doubled, &p).manifold);

  StrokeMesh moved = good;  // a boundary vertex off the outline
  for (size_t v = 0; v < moved.positions.size(); ++v)
    if (moved.boundary[v]) {
      moved.positions[v].x += 1e-4f;
      break;
    }
  EXPECT_FALSE(check_stroke_mesh(moved, &p).boundary_on_outline);

  StrokeMesh tiny = good;  // collapse a triangle to (almost) nothing
  const glm::uvec3 t = tiny.triangles.back();
  tiny.positions[t.x] = glm::mix(tiny.positions[t.y], tiny.positions[t.z], 0.5f) + glm::vec3(1e-9f, 1e-9f, 0);
  EXPECT_FALSE(check_stroke_mesh(tiny, &p).ok());

  StrokeMesh short_arrays = good;
  short_arrays.colors.pop_back();
  EXPECT_FALSE(check_stroke_mesh(short_arrays, &p).sizes);
}

TEST(MeshChecks, SpineDipsAreCounted) {
  // Three spine vertices in a row, the middle one lower than both.
  StrokeMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0},    {4, 0, 0},    {4, 2, 0},   {2, 2, 0},
                 {0, 2, 0}, {1, 1, 1.0f}, {2, 1, 0.5f}, {3, 1, 1.0f}};
  m.boundary = {1, 1, 1, 1, 1, 1, 0, 0, 0};
  m.spine = {0, 0, 0, 0, 0, 0, 1, 1, 1};
  m.triangles = {{0, 1, 7}, {0, 7, 6}, {1, 2, 8}, {1, 8, 7}, {2, 3, 8},
                 {3, 4, 8}, {4, 7, 8}, {4, 5, 6}, {4, 6, 7}, {5, 0, 6}};
  m.normals.assign(9, glm::vec3(0, 0, 1));
  m.colors.assign(9, glm::vec3(0.5f));
  MeshCheck c = check_stroke_mesh(m, nullptr);
  EXPECT_EQ(c.spine_dips, 1u);
  EXPECT_FALSE(c.ok());
  m.positions[7].z = 1.0f;
  c = check_stroke_mesh(m, nullptr);
  EXPECT_TRUE(c.ok()) << c.failure;
}

}  // namespace relievo
