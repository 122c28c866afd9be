// srgb_image: the layer images' encoder follows the sRGB curve and handles values outside [0, 1].
#include "canvas/layer_images.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/srgb.h"

namespace relievo {

TEST(SrgbImage, FollowsTheCurveMonotonically) {
  constexpr int kCount = 20000;
  Image<glm::vec3> linear(kCount, 1);
  for (int i = 0; i < kCount; ++i) linear(i, 0) = glm::vec3(float(i) / float(kCount - 1));
  const Image<Rgb8> encoded = srgb_image(linear);
  ASSERT_EQ(encoded.width, kCount);
  for (int i = 0; i < kCount; ++i) {
    const float c = linear(i, 0).r;
    EXPECT_LE(std::abs(int(encoded(i, 0).r) - int(to_unorm8(srgb_encode(c)))), 1) << c;
    EXPECT_EQ(encoded(i, 0).g, encoded(i, 0).r);
    if (i > 0) {
      EXPECT_GE(encoded(i, 0).r, encoded(i - 1, 0).r) << c;
    }
  }
  EXPECT_EQ(encoded(0, 0).r, 0);
  EXPECT_EQ(encoded(kCount - 1, 0).r, 255);
}

TEST(SrgbImage, ClampsAndTakesNanAsBlack) {
  Image<glm::vec3> linear(2, 2);
  linear(0, 0) = glm::vec3(-1.0f, 2.0f, std::nanf(""));
  linear(1, 0) = glm::vec3(0.5f, 0.0f, 1.0f);
  linear(0, 1) = glm::vec3(INFINITY, -INFINITY, 0.25f);
  const Image<Rgb8> encoded = srgb_image(linear);
  EXPECT_EQ(encoded(0, 0), Rgb8(0, 255, 0));
  EXPECT_EQ(encoded(1, 0), Rgb8(188, 0, 255));
  EXPECT_EQ(encoded(0, 1).r, 255);
  EXPECT_EQ(encoded(0, 1).g, 0);
  EXPECT_EQ(encoded(0, 1).b, to_srgb_unorm8(0.25f));
}

}  // namespace relievo
