#include "render/shadow_march.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.h"
#include "render/preview.h"

namespace relievo {
namespace {

constexpr int kWidth = 256, kHeight = 160;
constexpr float kCell = 1.0f / float(kWidth), kAspect = float(kHeight) / float(kWidth);
constexpr int kCentreX = 80, kCentreY = 80, kRadius = 40;
constexpr float kDomeHeight = 0.1f;  // relief units: 25.6 texels

// A smooth dome (a spherical cap reaching 0 at its circular rim) with, optionally, many small stroke-like
// bumps of random heights on it, the rim included.
Image<float> dome(bool bumps) {
  Image<float> h(kWidth, kHeight, 0.0f);
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
      const float r = std::hypot(float(i - kCentreX), float(j - kCentreY)) / float(kRadius);
      if (r < 1.0f) h(i, j) = kDomeHeight * std::sqrt(1.0f - r * r);
    }
  if (!bumps) return h;
  Rng rng(7, 1);
  for (int n = 0; n < 400; ++n) {
    const float angle = rng.uniform(0.0f, 6.2831853f), at = std::sqrt(rng.uniform(0.0f, 1.0f));
    const float bx = float(kCentreX) + at * float(kRadius - 2) * std::cos(angle);
    const float by = float(kCentreY) + at * float(kRadius - 2) * std::sin(angle);
    const float lift = rng.uniform(0.2f, 0.5f) * kDomeHeight, sigma = rng.uniform(1.5f, 3.0f);
    for (int j = int(by) - 9; j <= int(by) + 9; ++j)
      for (int i = int(bx) - 9; i <= int(bx) + 9; ++i) {
        if (!h.contains(i, j) || h(i, j) <= 0.0f) continue;
        const float d2 = (float(i) - bx) * (float(i) - bx) + (float(j) - by) * (float(j) - by);
        h(i, j) += lift * std::exp(-d2 / (2.0f * sigma * sigma));
      }
  }
  return h;
}

float top_of(const Image<float>& h) {
  return *std::max_element(h.pixels.begin(), h.pixels.end());
}

// The far edge of the dome's cast shadow on the canvas, per row: the largest x right of the dome whose
// canvas texel is in shadow, for the rows where there is one (light from the left, low).
std::vector<int> shadow_edge(const Image<float>& h, float light_size) {
  const ShadowMarcher marcher(h, kCell, kAspect, top_of(h), light_size);
  const glm::vec3 light = light_from_offset({-1.5f, 0.0f, 1.0f}, kAspect);
  std::vector<int> edge;
  for (int j = kCentreY - kRadius / 2; j <= kCentreY + kRadius / 2; ++j) {
    int last = -1;
    for (int i = kCentreX; i < kWidth; ++i) {
      if (h(i, j) > 0.0f) continue;
      const glm::vec3 p((float(i) + 0.5f) * kCell, kAspect - (float(j) + 0.5f) * kCell, 0.0f);
      if (marcher.visibility(p, light, 256) == 0.0f) last = i;
    }
    edge.push_back(last);
  }
  return edge;
}

// The largest |x_{j+1} − 2 x_j + x_{j−1}| along the edge: a spike shows as a large second difference.
int largest_second_difference(const std::vector<int>& edge) {
  int largest = 0;
  for (size_t k = 1; k + 1 < edge.size(); ++k) {
    EXPECT_GT(edge[k], kCentreX + kRadius) << "every row of the middle half casts a shadow onto the canvas";
    largest = std::max(largest, std::abs(edge[k + 1] - 2 * edge[k] + edge[k - 1]));
  }
  return largest;
}

TEST(ShadowMarcher, SmoothRimCastsASmoothShadowWhateverBumpsLieOnIt) {
  const float light_size = PreviewParams{}.light_size;
  // A plain dome: smooth with either light.
  EXPECT_LE(largest_second_difference(shadow_edge(dome(false), 0.0f)), 2);
  EXPECT_LE(largest_second_difference(shadow_edge(dome(false), light_size)), 2);
  // Stroke-like bumps on it: a point light draws each bump's tip as a spike along the shadow's edge; the
  // light of the preview's size follows the dome's smooth outline.
  const Image<float> bumpy = dome(true);
  EXPECT_GE(largest_second_difference(shadow_edge(bumpy, 0.0f)), 8);
  EXPECT_LE(largest_second_difference(shadow_edge(bumpy, light_size)), 3);
}

TEST(ShadowMarcher, LightSizeKeepsTheShadowLengthOfASmoothShape) {
  // The penumbra filter moves the edge of a smooth dome's shadow by a few texels at most.
  const std::vector<int> point = shadow_edge(dome(false), 0.0f);
  const std::vector<int> sized = shadow_edge(dome(false), PreviewParams{}.light_size);
  for (size_t k = 0; k < point.size(); ++k) EXPECT_NEAR(sized[k], point[k], 4) << k;
}

TEST(ShadowMarcher, WithALightSizeEqualsThePlainMarchSampleForSample) {
  const Image<float> h = dome(true);
  const float top = top_of(h);
  Rng rng(3, 5);
  for (const float light_size : {0.03f, 0.08f, 0.3f}) {
    const ShadowMarcher marcher(h, kCell, kAspect, top, light_size);
    int shadowed = 0;
    for (int n = 0; n < 3000; ++n) {
      const int i = int(rng.below(uint32_t(kWidth))), j = int(rng.below(uint32_t(kHeight)));
      const glm::vec3 p((float(i) + 0.5f) * kCell, kAspect - (float(j) + 0.5f) * kCell, h(i, j));
      const float angle = rng.uniform(0.0f, 6.2831853f);
      const glm::vec3 light = light_from_offset(
          {1.5f * std::cos(angle), 1.5f * std::sin(angle), rng.uniform(0.05f, 1.5f)}, kAspect);
      const float expected = marcher.visibility_plain(p, light, 256);
      ASSERT_EQ(marcher.visibility(p, light, 256), expected) << light_size << " " << n;
      shadowed += expected == 0.0f;
    }
    EXPECT_GT(shadowed, 150);  // both outcomes occur
    EXPECT_LT(shadowed, 2850);
  }
}

TEST(ShadowMarcher, OccluderHeightIsTheMapNearAndLowPassedFar) {
  const Image<float> h = dome(true);
  const ShadowMarcher marcher(h, kCell, kAspect, top_of(h), 0.1f);
  const glm::vec2 t(float(kCentreX) + 0.5f, float(kCentreY) + 0.5f);
  EXPECT_EQ(marcher.occluder_height(t, 5.0f), marcher.height_at_texel(t));  // penumbra under a texel
  // Far away the bumps average out: the low-passed heights vary far less over the dome than the map's.
  const auto spread = [&](float s) {
    float lo = 1e9f, hi = -1e9f;
    for (int k = -6; k <= 6; ++k) {
      const float v = marcher.occluder_height(t + glm::vec2(float(k), 0.0f), s) -
                      marcher.occluder_height(t + glm::vec2(float(k) + 1.0f, 0.0f), s);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return hi - lo;
  };
  EXPECT_LT(spread(160.0f), 0.25f * spread(0.0f));
}

TEST(LowPassPyramid, LevelsHalveRoundingUpWhileThePenumbraReachesThem) {
  EXPECT_EQ(low_pass_level_count(kWidth, kHeight, 0.0f), 1) << "a point light reads the map alone";
  // The diagonal is 302 texels: light size 0.01 reaches 3.02 texels, so levels 0 … 2 (2^1 < 3.02 ≤ 2^2).
  EXPECT_EQ(low_pass_level_count(kWidth, kHeight, 0.01f), 3);
  EXPECT_EQ(low_pass_level_count(kWidth, kHeight, PreviewParams{}.light_size), kLowPassMaxLevels);
  EXPECT_EQ(low_pass_level_count(kWidth, kHeight, std::numeric_limits<float>::infinity()), kLowPassMaxLevels);
  EXPECT_EQ(low_pass_level_count(5, 3, 10.0f), 3) << "5 × 3, 3 × 2, 2 × 1: no room to halve a side of 1";
  const Image<float> h = dome(true);
  const std::vector<Image<float>> levels = low_pass_pyramid(h, kLowPassMaxLevels);
  ASSERT_EQ(levels.size(), size_t(kLowPassMaxLevels));
  EXPECT_EQ(levels[0].pixels, h.pixels);
  for (size_t l = 1; l < levels.size(); ++l) {
    EXPECT_EQ(levels[l].width, (levels[l - 1].width + 1) / 2);
    EXPECT_EQ(levels[l].height, (levels[l - 1].height + 1) / 2);
  }
  // The filter keeps the mean (up to the border's repeated texels, zero here) and lowers the peaks.
  const auto mean = [](const Image<float>& image) {
    double sum = 0.0;
    for (float v : image.pixels) sum += v;
    return sum / double(image.pixels.size());
  };
  for (size_t l = 1; l < levels.size(); ++l) {
    EXPECT_NEAR(mean(levels[l]), mean(levels[0]), 1e-4 * mean(levels[0]) + 1e-7) << l;
    EXPECT_LE(top_of(levels[l]), top_of(levels[l - 1]));
  }
}

TEST(LowPassPyramid, IsWhatTheMarcherReadsAtWholeLevels) {
  const Image<float> h = dome(true);
  const float light_size = 0.1f;
  const ShadowMarcher marcher(h, kCell, kAspect, top_of(h), light_size);
  const std::vector<Image<float>> levels =
      low_pass_pyramid(h, low_pass_level_count(kWidth, kHeight, light_size));
  Rng rng(9, 0);
  for (int k = 0; k < 2000; ++k) {
    const glm::vec2 t(rng.uniform(-4.0f, float(kWidth) + 4.0f), rng.uniform(-4.0f, float(kHeight) + 4.0f));
    for (size_t l = 1; l < levels.size(); ++l) {
      const float s = float(1 << l) / light_size;  // a penumbra of 2^l texels: level l exactly
      const float expected = sample_bilinear(levels[l], t / float(1 << l));
      ASSERT_NEAR(marcher.occluder_height(t, s), expected, 1e-6f) << l << " " << t.x << "," << t.y;
    }
  }
}

}  // namespace
}  // namespace relievo
