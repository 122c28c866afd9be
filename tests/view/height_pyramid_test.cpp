#include "view/height_pyramid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace relievo::view {
namespace {

Image<float> random_heights(int w, int h, uint64_t seed) {
  Rng rng(seed, 0);
  Image<float> image(w, h);
  for (float& v : image.pixels) v = rng.uniform() < 0.7f ? 0.0f : rng.uniform(0.0f, 0.2f);
  return image;
}

TEST(HeightPyramid, LevelsHalveExactlyDownToOneTexel) {
  const auto levels = height_pyramid(random_heights(160, 90, 1));
  ASSERT_EQ(levels.size(), 9u);  // 256 × 128 → 1 × 1
  EXPECT_EQ(levels[0].width, 256);
  EXPECT_EQ(levels[0].height, 128);
  for (size_t l = 1; l < levels.size(); ++l) {
    EXPECT_EQ(levels[l].width, std::max(1, levels[l - 1].width / 2));
    EXPECT_EQ(levels[l].height, std::max(1, levels[l - 1].height / 2));
  }
  EXPECT_EQ(levels.back().width, 1);
  EXPECT_EQ(levels.back().height, 1);
}

TEST(HeightPyramid, BoundsEveryBilinearSampleOfItsCells) {
  const Image<float> heights = random_heights(37, 23, 2);
  const auto levels = height_pyramid(heights);
  Rng rng(3, 0);
  for (int k = 0; k < 20000; ++k) {
    // Anywhere over the map and a little beyond its edge (samples clamp there).
    const glm::vec2 at(rng.uniform(-2.0f, 39.0f), rng.uniform(-2.0f, 25.0f));
    const float sample = sample_bilinear(heights, at);
    const glm::ivec2 texel = glm::clamp(glm::ivec2(glm::floor(at)), glm::ivec2(0), glm::ivec2(36, 22));
    for (size_t l = 0; l < levels.size(); ++l) {
      const glm::ivec2 cell = texel >> int(l);
      // Up to float rounding of the interpolation, which the shadow test's bias dwarfs.
      ASSERT_GE(levels[l](cell.x, cell.y) + 1e-6f, sample) << "level " << l << " at " << at.x << ", " << at.y;
    }
  }
  float top = 0.0f;
  for (float v : heights.pixels) top = std::max(top, v);
  EXPECT_EQ(levels.back()(0, 0), top) << "the coarsest level is the maximum";
}

TEST(HeightPyramid, RejectsAnEmptyMap) {
  EXPECT_THROW(height_pyramid(Image<float>()), InputError);
}

}  // namespace
}  // namespace relievo::view
