#include "core/image.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace relievo {

TEST(Image, RowMajorIndexing) {
  Image<int> image(3, 2, 0);
  image(2, 1) = 7;
  EXPECT_EQ(image.pixels[1 * 3 + 2], 7);
  EXPECT_TRUE(image.contains(2, 1));
  EXPECT_FALSE(image.contains(3, 0));
  EXPECT_FALSE(image.contains(0, -1));
  EXPECT_EQ(image.clamped(10, 10), 7);
}

TEST(Image, ResetRefillsAndKeepsLargeEnoughStorage) {
  Image<float> image(1500, 1200, 2.0f);  // 7 MB: large enough for huge-page advice
  ASSERT_EQ(image.pixels.size(), 1500u * 1200u);
  EXPECT_TRUE(std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) { return v == 2.0f; }));
  const float* storage = image.pixels.data();
  image.reset(30, 20, -1.0f);
  EXPECT_EQ(image.width, 30);
  EXPECT_EQ(image.height, 20);
  ASSERT_EQ(image.pixels.size(), 600u);
  EXPECT_EQ(image.pixels.data(), storage);  // smaller: the storage stays
  EXPECT_TRUE(std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) { return v == -1.0f; }));
  image.reset(2000, 2000);
  ASSERT_EQ(image.pixels.size(), 4000000u);
  EXPECT_TRUE(std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) { return v == 0.0f; }));
  image(1999, 1999) = 5.0f;
  EXPECT_EQ(image.pixels.back(), 5.0f);
  image.reset(0, 0);
  EXPECT_TRUE(image.empty());
}

TEST(Image, BilinearReproducesLinearFunctions) {
  Image<float> image(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) image(x, y) = 2.0f * (float(x) + 0.5f) - 3.0f * (float(y) + 0.5f);
  for (float px : {1.0f, 2.25f, 4.5f, 6.9f})
    for (float py : {0.5f, 3.3f, 7.0f})
      EXPECT_NEAR(sample_bilinear(image, {px, py}), 2.0f * px - 3.0f * py, 1e-4f);
  // Pixel centres return the stored value exactly.
  EXPECT_FLOAT_EQ(sample_bilinear(image, {3.5f, 2.5f}), image(3, 2));
}

}  // namespace relievo
