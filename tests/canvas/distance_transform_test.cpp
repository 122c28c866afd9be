// The exact Euclidean distance transform against brute force.
#include "canvas/distance_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.h"

namespace relievo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Image<float> brute_force_squared(const Image<uint8_t>& seeds) {
  Image<float> result(seeds.width, seeds.height, kInf);
  for (int y = 0; y < seeds.height; ++y)
    for (int x = 0; x < seeds.width; ++x)
      for (int sy = 0; sy < seeds.height; ++sy)
        for (int sx = 0; sx < seeds.width; ++sx)
          if (seeds(sx, sy)) {
            const float d = float((x - sx) * (x - sx) + (y - sy) * (y - sy));
            result(x, y) = std::min(result(x, y), d);
          }
  return result;
}

TEST(DistanceTransform, EqualsBruteForceOnRandomMasks) {
  Rng rng(2024, 3);
  const int sizes[][2] = {{1, 1}, {1, 17}, {23, 1}, {37, 23}, {64, 64}, {50, 71}};
  const float densities[] = {0.002f, 0.02f, 0.2f, 0.7f};
  for (const auto& size : sizes)
    for (float density : densities) {
      Image<uint8_t> seeds(size[0], size[1], uint8_t(0));
      for (uint8_t& s : seeds.pixels) s = rng.uniform() < density ? 1 : 0;
      const Image<float> expected = brute_force_squared(seeds);
      const Image<float> squared = squared_distance_transform(seeds);
      const Image<float> distance = distance_transform(seeds);
      for (size_t i = 0; i < expected.pixels.size(); ++i) {
        ASSERT_EQ(squared.pixels[i], expected.pixels[i]) << size[0] << "x" << size[1] << " pixel " << i;
        ASSERT_EQ(distance.pixels[i], std::sqrt(expected.pixels[i]));
      }
    }
}

TEST(DistanceTransform, NoSeedIsInfiniteAndAllSeedsAreZero) {
  const Image<float> none = distance_transform(Image<uint8_t>(9, 5, uint8_t(0)));
  for (float v : none.pixels) EXPECT_EQ(v, kInf);
  const Image<float> all = distance_transform(Image<uint8_t>(9, 5, uint8_t(1)));
  for (float v : all.pixels) EXPECT_EQ(v, 0.0f);
}

TEST(DistanceTransform, OneDimensionalLowerEnvelopeOfArbitraryValues) {
  Rng rng(5, 0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + int(rng.below(40));
    std::vector<float> f(static_cast<size_t>(n)), out(static_cast<size_t>(n));
    for (float& v : f) v = rng.below(4) == 0 ? kInf : float(rng.below(300));
    squared_distance_transform_1d(f, out);
    for (int q = 0; q < n; ++q) {
      float best = kInf;
      for (int p = 0; p < n; ++p) best = std::min(best, float((q - p) * (q - p)) + f[size_t(p)]);
      ASSERT_EQ(out[size_t(q)], best) << "trial " << trial << " q " << q;
    }
  }
}

}  // namespace
}  // namespace relievo
