// Gradient and tangent of a distance field.
#include "canvas/contour_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "canvas/distance_transform.h"
#include "core/rng.h"

namespace relievo {
namespace {

TEST(ContourField, TangentIsUnitAndOrthogonalToTheGradient) {
  Rng rng(99, 4);
  Image<uint8_t> seeds(80, 60, uint8_t(0));
  for (uint8_t& s : seeds.pixels) s = rng.uniform() < 0.01f ? 1 : 0;
  const Image<glm::vec2> gradient = unit_gradient(distance_transform(seeds));
  const Image<glm::vec2> tangent = contour_tangent(gradient);
  int defined = 0;
  for (size_t i = 0; i < gradient.pixels.size(); ++i) {
    const glm::vec2 g = gradient.pixels[i], t = tangent.pixels[i];
    if (g == glm::vec2(0.0f)) {
      EXPECT_EQ(t, glm::vec2(0.0f));
      continue;
    }
    ++defined;
    EXPECT_NEAR(glm::length(g), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(g, t), 0.0f, 1e-6f);
  }
  EXPECT_GT(defined, int(gradient.pixels.size()) * 8 / 10);
}

TEST(ContourField, GradientOfASingleSeedPointsAwayFromIt) {
  Image<uint8_t> seeds(41, 41, uint8_t(0));
  seeds(20, 20) = 1;
  const Image<glm::vec2> gradient = unit_gradient(distance_transform(seeds));
  const Image<glm::vec2> tangent = contour_tangent(gradient);
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 41; ++x) {
      const glm::vec2 away(float(x - 20), float(y - 20));
      if (glm::length(away) < 3.0f) continue;
      // Central differences of the exact radial field: within a few degrees of radial.
      EXPECT_GT(glm::dot(gradient(x, y), glm::normalize(away)), 0.99f) << x << "," << y;
      EXPECT_LT(std::abs(glm::dot(tangent(x, y), glm::normalize(away))), 0.15f);
    }
}

TEST(ContourField, FlatOrInfiniteFieldsHaveNoDirection) {
  const Image<glm::vec2> flat = unit_gradient(Image<float>(8, 8, 3.0f));
  for (const glm::vec2& g : flat.pixels) EXPECT_EQ(g, glm::vec2(0.0f));
  const Image<glm::vec2> none = unit_gradient(distance_transform(Image<uint8_t>(8, 8, uint8_t(0))));
  for (const glm::vec2& g : none.pixels) EXPECT_EQ(g, glm::vec2(0.0f));
}

}  // namespace
}  // namespace relievo
