// Tone preprocessing: the contrast curve is a monotone cubic B-spline through (0, 0) and (1, 1), and
// quantisation gives ten levels.
#include "sketch/tone.h"

#include <gtest/gtest.h>

#include <set>

#include "core/error.h"

namespace relievo {
namespace {

TEST(ContrastCurve, IsMonotoneAndPinnedAtItsEndsForEveryAllowedWeight) {
  for (float w1 = -1.0f / 3.0f; w1 <= 1.0f / 3.0f; w1 += 1.0f / 30.0f)
    for (float w2 = -1.0f / 3.0f; w2 <= 1.0f / 3.0f; w2 += 1.0f / 30.0f) {
      const ContrastCurve curve{w1, w2};
      if (!curve.monotone()) {
        EXPECT_GT(w1 - w2, 1.0f / 3.0f - 1e-4f);  // the only way out of monotony
        continue;
      }
      EXPECT_NEAR(curve(0.0f), 0.0f, 1e-6f);
      EXPECT_NEAR(curve(1.0f), 1.0f, 1e-6f);
      float previous = 0.0f;
      for (int i = 1; i <= 200; ++i) {
        const float y = curve(float(i) / 200.0f);
        EXPECT_GE(y, previous - 1e-6f) << w1 << "," << w2 << " at " << i;
        previous = y;
      }
    }
}

TEST(ContrastCurve, AnSCurveSpreadsTheMidTonesAndARefusedOneThrows) {
  const ContrastCurve s{-0.2f, 0.2f};
  EXPECT_LT(s(0.25f), 0.25f);  // shadows darker
  EXPECT_GT(s(0.75f), 0.75f);  // highlights lighter
  EXPECT_NEAR(s(0.5f), 0.5f, 1e-5f);
  EXPECT_NEAR(ContrastCurve({0.0f, 0.0f})(0.3f), 0.3f, 1e-5f);  // zero weights: the identity
  const ContrastCurve folded{0.3f, -0.3f};
  EXPECT_FALSE(folded.monotone());
  EXPECT_THROW(apply_contrast(Image<float>(4, 4, 0.5f), folded), InputError);
}

TEST(ToneLevels, AGradientQuantisesToExactlyTenLevelsInOrder) {
  Image<float> ramp(1000, 1);
  for (int x = 0; x < 1000; ++x) ramp(x, 0) = float(x) / 999.0f;
  const Image<uint8_t> levels = quantize_tone(ramp);
  std::set<int> seen(levels.pixels.begin(), levels.pixels.end());
  EXPECT_EQ(seen.size(), size_t(kToneLevels));
  EXPECT_EQ(*seen.begin(), 0);
  EXPECT_EQ(*seen.rbegin(), 9);
  for (int x = 1; x < 1000; ++x) EXPECT_GE(levels(x, 0), levels(x - 1, 0));
  EXPECT_EQ(tone_level(-0.5f), 0);
  EXPECT_EQ(tone_level(2.0f), 9);
}

TEST(Sharpening, RaisesTheStepOfAnEdgeAndKeepsFlatParts) {
  Image<float> step(64, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 64; ++x) step(x, y) = x < 32 ? 0.3f : 0.7f;
  const Image<float> sharp = sharpen_high_band(step, 1.0f, 2.0f);
  EXPECT_LT(sharp(30, 4), 0.3f);
  EXPECT_GT(sharp(33, 4), 0.7f);
  EXPECT_NEAR(sharp(5, 4), 0.3f, 1e-4f);
}

}  // namespace
}  // namespace relievo
