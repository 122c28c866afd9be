// core/srgb.h: the table encoder against the transfer formula it replaces.
#include "core/srgb.h"

#include <gtest/gtest.h>

#include <cmath>

namespace relievo {

TEST(Srgb, TableEncodingEqualsTheFormula) {
  int mismatches = 0;
  for (int n = 0; n <= 200000; ++n) {
    const float c = float(n) / 200000.0f;
    const float code = srgb_encode(c) * 255.0f;
    const uint8_t expected = to_unorm8(srgb_encode(c));
    if (to_srgb_unorm8(c) == expected) continue;
    // Only where the formula itself lands on a rounding boundary (float noise) may they differ, by one.
    EXPECT_NEAR(code - std::floor(code), 0.5f, 1e-3f) << c;
    EXPECT_LE(std::abs(int(to_srgb_unorm8(c)) - int(expected)), 1);
    ++mismatches;
  }
  EXPECT_LT(mismatches, 20);
  EXPECT_EQ(to_srgb_unorm8(-1.0f), 0);
  EXPECT_EQ(to_srgb_unorm8(2.0f), 255);
  EXPECT_EQ(to_srgb_unorm8(std::nanf("")), 0);
}

// The canvas layer images round linear values to multiples of 1/4096 before encoding; on that grid the
// table must agree with the formula everywhere.
TEST(Srgb, TableEqualsTheFormulaOnTheGridOf4096Steps) {
  for (int step = 0; step <= 4096; ++step) {
    const float c = float(step) / 4096.0f;
    EXPECT_EQ(to_srgb_unorm8(c), to_unorm8(srgb_encode(c))) << step;
  }
}

TEST(Srgb, DecodeInvertsEncode) {
  for (int n = 0; n <= 1000; ++n) {
    const float c = float(n) / 1000.0f;
    EXPECT_NEAR(srgb_decode(srgb_encode(c)), c, 1e-6f) << c;
  }
  EXPECT_EQ(to_srgb8(glm::vec3(0.5f)).r, 188);  // the standard curve: 0.5 linear is 188/255 encoded
  for (int code = 0; code < 256; ++code) {
    const Rgb8 encoded{uint8_t(code), uint8_t(code), uint8_t(code)};
    EXPECT_EQ(to_srgb8(from_srgb8(encoded)), encoded) << code;
  }
}

}  // namespace relievo
