// CIELAB conversions and colour differences against published values.
#include "palette/color_space.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace relievo {
namespace {

TEST(ColorSpace, WhiteBlackAndPrimariesHaveTheirLabValues) {
  const Lab white = lab_from_linear(glm::vec3(1.0f));
  EXPECT_NEAR(white.x, 100.0f, 0.01f);
  EXPECT_NEAR(white.y, 0.0f, 0.01f);
  EXPECT_NEAR(white.z, 0.0f, 0.01f);
  EXPECT_NEAR(lab_from_linear(glm::vec3(0.0f)).x, 0.0f, 1e-4f);
  // sRGB red (255, 0, 0): L* 53.24, a* 80.09, b* 67.20 (D65).
  const Lab red = lab_from_linear({1.0f, 0.0f, 0.0f});
  EXPECT_NEAR(red.x, 53.24f, 0.05f);
  EXPECT_NEAR(red.y, 80.09f, 0.1f);
  EXPECT_NEAR(red.z, 67.20f, 0.1f);
}

TEST(ColorSpace, LabAndLchRoundTrip) {
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 c{rng.uniform(), rng.uniform(), rng.uniform()};
    const glm::vec3 back = linear_from_lab(lab_from_linear(c));
    EXPECT_NEAR(back.r, c.r, 1e-4f);
    EXPECT_NEAR(back.g, c.g, 1e-4f);
    EXPECT_NEAR(back.b, c.b, 1e-4f);
    const Lab lab = lab_from_linear(c);
    EXPECT_LT(delta_e76(lab_from_lch(lch_from_lab(lab)), lab), 1e-3f);
    EXPECT_TRUE(in_srgb_gamut(lab));
  }
}

// Test pairs of Sharma, Wu & Dalal (2005), "The CIEDE2000 color-difference formula", Table 1.
TEST(ColorSpace, Ciede2000MatchesSharmasTestData) {
  struct Pair {
    Lab a, b;
    float expected;
  };
  const Pair pairs[] = {
      {{50.0f, 2.6772f, -79.7751f}, {50.0f, 0.0f, -82.7485f}, 2.0425f},
      {{50.0f, 3.1571f, -77.2803f}, {50.0f, 0.0f, -82.7485f}, 2.8615f},
      {{50.0f, 2.8361f, -74.0200f}, {50.0f, 0.0f, -82.7485f}, 3.4412f},
      {{50.0f, 0.0f, 0.0f}, {50.0f, -1.0f, 2.0f}, 2.3669f},
      {{50.0f, 2.5f, 0.0f}, {73.0f, 25.0f, -18.0f}, 27.1492f},
      {{60.2574f, -34.0099f, 36.2677f}, {60.4626f, -34.1751f, 39.4387f}, 1.2644f},
  };
  for (const Pair& p : pairs) {
    EXPECT_NEAR(delta_e2000(p.a, p.b), p.expected, 2e-3f);
    EXPECT_NEAR(delta_e2000(p.b, p.a), p.expected, 2e-3f) << "symmetric";
  }
  EXPECT_EQ(delta_e2000(Lab(40.0f, 10.0f, -5.0f), Lab(40.0f, 10.0f, -5.0f)), 0.0f);
}

TEST(ColorSpace, OutOfGamutColoursLoseChromaOnly) {
  const Lab vivid{60.0f, 120.0f, -20.0f};  // far outside sRGB
  ASSERT_FALSE(in_srgb_gamut(vivid));
  const Lab fitted = fit_to_srgb_gamut(vivid);
  EXPECT_TRUE(in_srgb_gamut(fitted, 1e-3f));
  const Lch a = lch_from_lab(vivid), b = lch_from_lab(fitted);
  EXPECT_NEAR(b.x, a.x, 1e-3f);
  EXPECT_NEAR(b.z, a.z, 0.01f);
  EXPECT_LT(b.y, a.y);
  EXPECT_GT(b.y, 20.0f) << "as much chroma as the gamut allows, not grey";
}

}  // namespace
}  // namespace relievo
