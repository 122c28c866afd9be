#include "form/form_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "mesh/manifold.h"

namespace relievo {
namespace {

// A smooth round bump of height `top` (cos² profile) over an ellipse in the middle of a W×H field, 0
// around it: a form base without creases.
Image<float> bump_field(int w, int h, float top) {
  Image<float> field(w, h, 0.0f);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float u = (float(i) + 0.5f) / float(w) * 2.0f - 1.0f,
                  v = (float(j) + 0.5f) / float(h) * 2.0f - 1.0f;
      const float r2 = (u * u + v * v) / 0.5f;
      if (r2 < 1.0f) field(i, j) = top * std::pow(std::cos(1.5707964f * std::sqrt(r2)), 2.0f);
    }
  return field;
}

// Largest |mesh − field| at the field's pixel centres: each triangle's pixels by barycentric weights.
float largest_deviation(const FormMesh& mesh, const Image<float>& field) {
  const float w = float(field.width);
  float worst = 0.0f;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const float aspect = float(field.height) / w;
    const int i0 = int(std::floor(std::min({a.x, b.x, c.x}) * w)),
              i1 = int(std::ceil(std::max({a.x, b.x, c.x}) * w));
    const int j0 = int(std::floor((aspect - std::max({a.y, b.y, c.y})) * w));
    const int j1 = int(std::ceil((aspect - std::min({a.y, b.y, c.y})) * w));
    for (int j = std::max(j0, 0); j < std::min(j1, field.height); ++j)
      for (int i = std::max(i0, 0); i < std::min(i1, field.width); ++i) {
        const glm::vec2 p((float(i) + 0.5f) / w, aspect - (float(j) + 0.5f) / w);
        const float wa = ((b.x - p.x) * (c.y - p.y) - (b.y - p.y) * (c.x - p.x)) / area;
        const float wb = ((c.x - p.x) * (a.y - p.y) - (c.y - p.y) * (a.x - p.x)) / area;
        const float wc = 1.0f - wa - wb;
        if (wa < -1e-5f || wb < -1e-5f || wc < -1e-5f) continue;
        worst = std::max(worst, std::abs(wa * a.z + wb * b.z + wc * c.z - field(i, j)));
      }
  }
  return worst;
}

TEST(FormMesh, FewTrianglesWithinTheTolerance) {
  const Image<float> field = bump_field(256, 192, 0.12f);
  FormMeshParams params;
  params.tolerance = 5e-4f;
  const FormMesh mesh = form_mesh(field, 0.75f, params);
  EXPECT_LT(mesh.triangles.size(), field.pixels.size() / 8);
  EXPECT_GT(mesh.triangles.size(), 100u);
  EXPECT_LE(mesh.max_error, params.tolerance);
  // Between grid nodes the field is the bilinear interpolation of pixel centres: the mesh may leave it by
  // a little more than at the nodes.
  EXPECT_LT(largest_deviation(mesh, field), 1.5f * params.tolerance);
}

TEST(FormMesh, CrackFreeCoverOfTheCanvasFacingUp) {
  const Image<float> field = bump_field(200, 120, 0.1f);
  const FormMesh mesh = form_mesh(field, 0.6f, {});
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  // Every triangle faces +z, and their projected areas add up to the canvas: no gaps, no overlaps.
  double area = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    const float twice = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GT(twice, 0.0f);
    area += 0.5 * double(twice);
  }
  EXPECT_NEAR(area, 0.6, 1e-5);
  // A T-junction would leave an edge used once inside the canvas: every boundary edge lies on its border.
  const EdgeTopology topology = edge_topology(mesh.positions.size(), mesh.triangles);
  EXPECT_TRUE(topology.manifold);
  size_t border = 0;
  const auto on_border = [](glm::vec3 p) {
    return p.x < 1e-6f || p.x > 1.0f - 1e-6f || p.y < 1e-6f || p.y > 0.6f - 1e-6f;
  };
  for (const glm::vec3& p : mesh.positions) border += on_border(p) ? 1 : 0;
  EXPECT_EQ(topology.boundary_edges, border);  // a closed loop of border vertices: as many edges
  for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(FormMesh, FlatFieldTakesFewTriangles) {
  const FormMesh mesh = form_mesh(Image<float>(256, 256, 0.0f), 1.0f, {});
  EXPECT_EQ(mesh.leaves, 16u);  // one leaf per 64-cell root
  EXPECT_EQ(mesh.triangles.size(), 64u);
}

TEST(FormMesh, BadParametersAreInputErrors) {
  EXPECT_THROW(form_mesh(Image<float>(), 1.0f, {}), InputError);
  EXPECT_THROW(form_mesh(Image<float>(4, 4), 0.0f, {}), InputError);
  FormMeshParams bad;
  bad.block = 48;
  EXPECT_THROW(form_mesh(Image<float>(4, 4), 1.0f, bad), InputError);
  bad = {};
  bad.tolerance = 0.0f;
  EXPECT_THROW(form_mesh(Image<float>(4, 4), 1.0f, bad), InputError);
}

}  // namespace
}  // namespace relievo
