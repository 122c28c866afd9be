// The stretching factor ρ of equation (1) against the distance between the images of two nearby
// parallel lines, measured through the mapping itself: on the paper's Fig. 1 map and on a UV sphere in
// perspective.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "penink/domain.h"
#include "penink/stretching.h"
#include "penink_helpers.h"

namespace relievo {
namespace {

// Distance from the image of the line through w + ε·n to the image of the line through w (direction h),
// per unit ε: the measured ρ.
template <class Map>
float measured_stretch(const Map& map, glm::vec2 w, glm::vec2 n, float epsilon) {
  const glm::vec2 h(-n.y, n.x);
  const glm::vec2 p0 = map(w), along = map(w + epsilon * h) - map(w - epsilon * h);
  const glm::vec2 p1 = map(w + epsilon * n);
  const glm::vec2 t = glm::normalize(along), d = p1 - p0;
  return std::abs(t.x * d.y - t.y * d.x) / epsilon;
}

TEST(PeninkStretching, EquationOneMatchesTheFigureOneMap) {
  const auto map = [](glm::vec2 w) { return glm::vec2(w.x, w.y + w.y * std::exp(std::sin(w.x))); };
  for (float u : {0.0f, 0.7f, 2.0f, 4.5f})
    for (float v : {0.2f, 1.0f, 3.0f})
      for (glm::vec2 n : {glm::vec2(0, 1), glm::vec2(1, 0), glm::normalize(glm::vec2(1, 1))}) {
        const float e = std::exp(std::sin(u));
        const glm::mat2 j(glm::vec2(1.0f, v * e * std::cos(u)), glm::vec2(0.0f, 1.0f + e));  // columns ∂/∂u, ∂/∂v
        EXPECT_NEAR(stretching_factor(j, n), measured_stretch(map, {u, v}, n, 1e-3f), 2e-2f) << u << "," << v;
      }
}

TEST(PeninkStretching, EquationOneMatchesASphereInPerspective) {
  const Mesh sphere = test::make_uv_sphere(1.0f, 24, 48);
  const SurfaceDomain domain = penink_domain(sphere, nullptr);
  const std::vector<FaceFrame> frames = face_frames(sphere, domain);
  const CanvasResult canvas = test::penink_canvas(sphere, 512);
  const PixelProjection projection(canvas.camera);
  size_t checked = 0;
  for (size_t f = 0; f < sphere.triangles.size(); f += 37) {
    const glm::uvec3 t = sphere.triangles[f];
    const glm::vec3 centre = (sphere.positions[t.x] + sphere.positions[t.y] + sphere.positions[t.z]) / 3.0f;
    if (glm::dot(centre, canvas.camera.eye - centre) <= 0.2f) continue;  // facing away or grazing
    const glm::vec2 w0 = (domain.corner_uv[f][0] + domain.corner_uv[f][1] + domain.corner_uv[f][2]) / 3.0f;
    // The face's affine map from uv to the surface, then the camera.
    const auto map = [&](glm::vec2 w) {
      return projection.pixel(centre + (w.x - w0.x) * frames[f].dp_du + (w.y - w0.y) * frames[f].dp_dv);
    };
    for (glm::vec2 n : {glm::vec2(0, 1), glm::vec2(1, 0), glm::normalize(glm::vec2(2, 1))}) {
      const float rho = stretching_factor(image_jacobian(projection, centre, frames[f]), n);
      EXPECT_NEAR(rho, measured_stretch(map, w0, n, 5e-3f), 1e-2f * rho) << f;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30u);
}

TEST(PeninkStretching, DomainChartsAreScaledToTheirSurfaceArea) {
  const Mesh sphere = test::make_uv_sphere(2.0f, 24, 48);
  const SurfaceDomain domain = penink_domain(sphere, nullptr);
  double uv_area = 0.0, area = 0.0;
  for (size_t f = 0; f < sphere.triangles.size(); ++f) {
    const auto& w = domain.corner_uv[f];
    const glm::vec2 a = w[1] - w[0], b = w[2] - w[0];
    uv_area += 0.5 * std::abs(a.x * b.y - a.y * b.x);
    const glm::uvec3 t = sphere.triangles[f];
    area += 0.5 * glm::length(glm::cross(sphere.positions[t.y] - sphere.positions[t.x], sphere.positions[t.z] - sphere.positions[t.x]));
  }
  EXPECT_NEAR(uv_area, area, 1e-3 * area);
  EXPECT_EQ(domain.chart_count, 1u);
  EXPECT_TRUE(domain.from_texcoords);
  // Without texture coordinates the domain is computed, with a warning saying so.
  Mesh bare = sphere;
  bare.corner_texcoords.clear();
  std::string warning;
  const SurfaceDomain computed = penink_domain(bare, &warning);
  EXPECT_FALSE(computed.from_texcoords);
  EXPECT_NE(warning.find("computing a parameterisation"), std::string::npos) << warning;
  EXPECT_GT(computed.chart_count, 1u);  // a closed sphere is no disk
  ASSERT_EQ(computed.corner_uv.size(), bare.triangles.size());
}

}  // namespace
}  // namespace relievo
