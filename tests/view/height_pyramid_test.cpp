#include "view/height_pyramid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "render/shadow_march.h"

namespace relievo::view {
namespace {

Image<float> random_heights(int w, int h, uint64_t seed) {
  Rng rng(seed, 0);
  Image<float> image(w, h);
  for (float& v : image.pixels) v = rng.uniform() < 0.7f ? 0.0f : rng.uniform(0.0f, 0.2f);
  return image;
}

TEST(HeightPyramid, LevelsHalveExactlyDownToOneTexel) {
  const Image<float> heights = random_heights(160, 90, 1);
  for (const int count : {1, kLowPassMaxLevels}) {
    const auto layers = height_pyramid(low_pass_pyramid(heights, count));
    ASSERT_EQ(layers.size(), size_t(count)) << "one layer per low-pass level";
    for (const auto& levels : layers) {
      ASSERT_EQ(levels.size(), 8u);  // 256 × 128 padded: mip levels 1 (128 × 64) … 8 (1 × 1)
      EXPECT_EQ(levels[0].width, 128);
      EXPECT_EQ(levels[0].height, 64);
      for (size_t l = 1; l < levels.size(); ++l) {
        EXPECT_EQ(levels[l].width, std::max(1, levels[l - 1].width / 2));
        EXPECT_EQ(levels[l].height, std::max(1, levels[l - 1].height / 2));
      }
      EXPECT_EQ(levels.back().width, 1);
      EXPECT_EQ(levels.back().height, 1);
    }
  }
}

TEST(HeightPyramid, BoundsEveryBilinearReadOfItsLevelAndCoarserOnesInItsCells) {
  // Odd sides: the low-pass levels reach past the map's far edge.
  const Image<float> heights = random_heights(37, 23, 2);
  const std::vector<Image<float>> low_pass = low_pass_pyramid(heights, kLowPassMaxLevels);
  ASSERT_EQ(low_pass.size(), size_t(kLowPassMaxLevels));
  const auto layers = height_pyramid(low_pass);
  Rng rng(3, 0);
  for (int k = 0; k < 20000; ++k) {
    // Anywhere over the map and well beyond its edge (reads clamp there).
    const glm::vec2 at(rng.uniform(-20.0f, 57.0f), rng.uniform(-20.0f, 43.0f));
    const glm::ivec2 texel = glm::clamp(glm::ivec2(glm::floor(at)), glm::ivec2(0), glm::ivec2(36, 22));
    for (size_t read = 0; read < low_pass.size(); ++read) {
      // Low-pass level `read` at map texel position `at`: its texel k is centred at (k + ½)·2^read.
      const float sample = sample_bilinear(low_pass[read], at / float(1 << read));
      for (size_t layer = 0; layer <= read; ++layer)
        for (size_t l = 0; l < layers[layer].size(); ++l) {
          const glm::ivec2 cell = texel >> int(l + 1);  // index l holds mip level l + 1
          // Up to float rounding of the interpolation, which the shadow test's bias dwarfs.
          ASSERT_GE(layers[layer][l](cell.x, cell.y) + 1e-6f, sample)
              << "level " << read << ", layer " << layer << ", mip " << l << " at " << at.x << ", " << at.y;
        }
    }
  }
  float top = 0.0f;
  for (float v : heights.pixels) top = std::max(top, v);
  EXPECT_EQ(layers[0].back()(0, 0), top) << "the coarsest level of layer 0 is the map's maximum";
  // Coarser layers drop the finer levels' sharp peaks: they bound lower somewhere, never higher.
  bool lower = false;
  for (size_t layer = 1; layer < layers.size(); ++layer)
    for (size_t k = 0; k < layers[layer][0].pixels.size(); ++k) {
      ASSERT_LE(layers[layer][0].pixels[k], layers[layer - 1][0].pixels[k]);
      lower |= layers[layer][0].pixels[k] < layers[layer - 1][0].pixels[k];
    }
  EXPECT_TRUE(lower);
}

TEST(HeightPyramid, BoundsTheCpuMarchersOccluderHeights) {
  const Image<float> heights = random_heights(61, 45, 4);
  const float light_size = 0.2f;
  const ShadowMarcher marcher(heights, 1.0f / 61.0f, 45.0f / 61.0f, 0.2f, light_size);
  const auto layers = height_pyramid(low_pass_pyramid(heights, low_pass_level_count(61, 45, light_size)));
  Rng rng(5, 0);
  for (int k = 0; k < 20000; ++k) {
    const glm::vec2 at(rng.uniform(-5.0f, 66.0f), rng.uniform(-5.0f, 50.0f));
    const float s = rng.uniform(0.0f, 120.0f);
    const glm::ivec2 texel = glm::clamp(glm::ivec2(glm::floor(at)), glm::ivec2(0), glm::ivec2(60, 44));
    ASSERT_GE(layers[0][0](texel.x >> 1, texel.y >> 1) + 1e-6f, marcher.occluder_height(at, s)) << k;
  }
}

TEST(HeightPyramid, TextureLevelsHalveAsGlMipsAndSampleAsTheCpuLevels) {
  const Image<float> heights = random_heights(45, 29, 6);
  const std::vector<Image<float>> low_pass = low_pass_pyramid(heights, kLowPassMaxLevels);
  const std::vector<Image<float>> levels = low_pass_texture_levels(low_pass);
  ASSERT_EQ(levels.size(), low_pass.size());
  EXPECT_EQ(levels[0].width, 48);  // 45 and 29 rounded up to multiples of 2^4
  EXPECT_EQ(levels[0].height, 32);
  for (size_t l = 1; l < levels.size(); ++l) {
    EXPECT_EQ(levels[l].width, levels[l - 1].width / 2) << "OpenGL's mip sizes: ⌊half⌋";
    EXPECT_EQ(levels[l].height, levels[l - 1].height / 2);
  }
  // GL reads level l at uv = t / (P, Q), i.e. at texel position t / 2^l of that level, clamped to its edge.
  Rng rng(7, 0);
  for (int k = 0; k < 20000; ++k) {
    const glm::vec2 t(rng.uniform(-10.0f, 60.0f), rng.uniform(-10.0f, 40.0f));
    for (size_t l = 0; l < levels.size(); ++l) {
      const glm::vec2 at = t / float(1 << l);
      ASSERT_EQ(sample_bilinear(levels[l], at), sample_bilinear(low_pass[l], at))
          << l << " " << t.x << "," << t.y;
    }
  }
}

TEST(HeightPyramid, RejectsAnEmptyMap) {
  EXPECT_THROW(height_pyramid({Image<float>()}), InputError);
  EXPECT_THROW(height_pyramid({}), InputError);
  EXPECT_THROW(low_pass_texture_levels({}), InputError);
}

}  // namespace
}  // namespace relievo::view
