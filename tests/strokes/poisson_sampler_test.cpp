#include "strokes/poisson_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "random_fields.h"
#include "seed_index.h"

namespace relievo {
namespace {

using test::blob_mask;
using test::noise_field;
using test::smooth_random_field;

std::vector<glm::vec2> positions(const std::vector<Seed>& seeds) {
  std::vector<glm::vec2> p;
  for (const Seed& s : seeds) p.push_back(s.position);
  return p;
}

// Checks the spacing guarantee and that each seed's radius and detail are those of its pixel.
void expect_guarantees(const SampleResult& result, const Image<float>& detail, const Image<uint8_t>& mask,
                       const SamplerParams& params) {
  const std::vector<glm::vec2> points = positions(result.seeds);
  const test::PointIndex index(points, params.r_max, detail.width, detail.height);
  size_t violations = 0, wrong_radius = 0, off_mask = 0;
  for (size_t i = 0; i < result.seeds.size(); ++i) {
    const Seed& s = result.seeds[i];
    const int px = int(std::floor(s.position.x)), py = int(std::floor(s.position.y));
    ASSERT_TRUE(detail.contains(px, py));
    const bool on_mask = mask(px, py) != 0;
    off_mask += !on_mask && params.background_radius <= 0.0f;
    const float expected = on_mask ? sample_radius(detail(px, py), params) : params.background_radius;
    wrong_radius += std::abs(s.radius - expected) > 1e-5f;
    index.visit(s.position, params.r_max, [&](size_t j) {
      if (j == i) return;
      const float need = std::min(s.radius, result.seeds[j].radius);
      violations += glm::distance(s.position, result.seeds[j].position) < need - 1e-4f;
    });
  }
  EXPECT_EQ(violations, 0u);
  EXPECT_EQ(wrong_radius, 0u);
  EXPECT_EQ(off_mask, 0u);
}

TEST(SamplePoisson, SpacingGuaranteeHoldsOnRandomDetailFields) {
  const int w = 240, h = 200;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    SamplerParams params;
    params.r_min = 1.5f + float(seed) * 0.5f;
    params.r_max = params.r_min * (1.0f + float(seed));
    for (int kind = 0; kind < 2; ++kind) {
      const Image<float> detail = kind == 0 ? smooth_random_field(w, h, seed) : noise_field(w, h, seed);
      const Image<uint8_t> mask = blob_mask(w, h, seed, 6);
      const SampleResult result = sample_poisson(detail, mask, params, seed);
      ASSERT_GT(result.seeds.size(), 20u) << "seed " << seed;
      expect_guarantees(result, detail, mask, params);
    }
  }
}

TEST(SamplePoisson, BackgroundSamplesUseTheBackgroundRadius) {
  const int w = 160, h = 160;
  const Image<float> detail = smooth_random_field(w, h, 5);
  const Image<uint8_t> mask = blob_mask(w, h, 5, 3);
  SamplerParams params;
  params.background_radius = 12.0f;
  params.r_max = 12.0f;
  const SampleResult result = sample_poisson(detail, mask, params);
  size_t background = 0;
  for (const Seed& s : result.seeds) background += mask(int(s.position.x), int(s.position.y)) == 0;
  EXPECT_GT(background, 20u);
  expect_guarantees(result, detail, mask, params);
}

TEST(SamplePoisson, DensityFollowsDetailAsTheSquaredRadiusRatio) {
  // Left half red = 1 (r_min), right half red = 0 (r_max); count in windows away from the seam and edges.
  const int w = 640, h = 320;
  Image<float> detail(w, h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w / 2; ++x) detail(x, y) = 1.0f;
  const Image<uint8_t> mask(w, h, 1);
  for (uint64_t seed : {1u, 2u}) {
    const SamplerParams params;
    const SampleResult result = sample_poisson(detail, mask, params, seed);
    const float margin = 3.0f * params.r_max;
    auto count_in = [&](float x0, float x1) {
      size_t n = 0;
      for (const Seed& s : result.seeds)
        n += s.position.x >= x0 && s.position.x < x1 && s.position.y >= margin &&
             s.position.y < float(h) - margin;
      return double(n) / double((x1 - x0) * (float(h) - 2.0f * margin));
    };
    const double dense = count_in(margin, float(w) / 2.0f - margin);
    const double sparse = count_in(float(w) / 2.0f + margin, float(w) - margin);
    const double expected = double(params.r_max * params.r_max) / double(params.r_min * params.r_min);
    ASSERT_GT(sparse, 0.0);
    EXPECT_NEAR(dense / sparse, expected, 0.25 * expected) << "dense " << dense << " sparse " << sparse;
    RecordProperty("density_ratio_seed_" + std::to_string(seed), std::to_string(dense / sparse));
  }
}

// Fraction of mask pixels whose centre is farther than 2·r(x) from every seed; also checks the precise
// statement: a seed q within max(r(q), r(x) + 0.36) of every pixel centre x.
void expect_coverage(const Image<float>& detail, const Image<uint8_t>& mask, const SamplerParams& params) {
  const SampleResult result = sample_poisson(detail, mask, params);
  const std::vector<glm::vec2> points = positions(result.seeds);
  const test::PointIndex index(points, params.r_max, detail.width, detail.height);
  size_t covered = 0, far = 0, unexplained = 0;
  for (int y = 0; y < detail.height; ++y)
    for (int x = 0; x < detail.width; ++x) {
      if (mask(x, y) == 0) continue;
      ++covered;
      const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
      const float r = sample_radius(detail(x, y), params);
      far += index.nearest_distance(c, 2.0f * r) > 2.0f * r;
      bool explained = false;
      index.visit(c, params.r_max + 1.0f, [&](size_t j) {
        const float d = glm::distance(c, points[j]);
        explained = explained || d <= result.seeds[j].radius + 1e-4f || d < r + 0.36f;
      });
      unexplained += !explained;
    }
  ASSERT_GT(covered, 0u);
  EXPECT_LT(double(far) / double(covered), 0.01) << far << " of " << covered;
  EXPECT_EQ(unexplained, 0u);
}

TEST(SamplePoisson, CoverageIsNearMaximalOnDisconnectedAndThinRegions) {
  const int w = 256, h = 256;
  SamplerParams params;
  // Many disconnected blobs, tiny ones included.
  expect_coverage(smooth_random_field(w, h, 7), blob_mask(w, h, 7, 40), params);
  // One-pixel lines and a ring: shapes the annulus jumps across.
  Image<uint8_t> lines(w, h, 0);
  for (int i = 0; i < w; ++i) {
    lines(i, 20) = 1;
    lines(40, i) = 1;
    lines(i, std::min(h - 1, i / 2 + 60)) = 1;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = std::hypot(float(x) - 170.0f, float(y) - 170.0f);
      if (d > 50.0f && d < 53.0f) lines(x, y) = 1;
    }
  expect_coverage(noise_field(w, h, 8), lines, params);
  // The whole canvas, white-noise detail.
  expect_coverage(noise_field(w, h, 9), Image<uint8_t>(w, h, 1), params);
}

TEST(SamplePoisson, SameSeedSameSamplesOtherSeedOtherSamples) {
  const Image<float> detail = smooth_random_field(200, 150, 3);
  const Image<uint8_t> mask = blob_mask(200, 150, 3, 5);
  const SamplerParams params;
  const SampleResult a = sample_poisson(detail, mask, params, 42);
  const SampleResult b = sample_poisson(detail, mask, params, 42);
  ASSERT_EQ(a.seeds.size(), b.seeds.size());
  for (size_t i = 0; i < a.seeds.size(); ++i) {
    EXPECT_EQ(a.seeds[i].position, b.seeds[i].position);
    EXPECT_EQ(a.seeds[i].radius, b.seeds[i].radius);
  }
  const SampleResult c = sample_poisson(detail, mask, params, 43);
  size_t same = 0;
  for (size_t i = 0; i < std::min(a.seeds.size(), c.seeds.size()); ++i)
    same += a.seeds[i].position == c.seeds[i].position;
  EXPECT_LT(same, a.seeds.size() / 10);
}

TEST(SamplePoisson, ReusedOrFreshScratchGivesTheSameSamples) {
  // The scratch memory earlier calls left behind (grids of other sizes and cell layouts, whose taken
  // cells each call clears again, a longer seed list) must not show.
  const Image<float> big_detail = smooth_random_field(320, 240, 8);
  const Image<uint8_t> big_mask(320, 240, 1);
  const Image<float> detail = smooth_random_field(200, 150, 3);
  const Image<uint8_t> mask = blob_mask(200, 150, 3, 5);
  SamplerParams params;
  SamplerParams other = params;  // finer cells, other coarse levels
  other.r_min = 1.5f;
  other.r_max = 11.0f;
  SamplerParams one_radius = params;  // no coarse levels at all
  one_radius.r_min = one_radius.r_max = 3.0f;
  release_sampler_scratch();
  const SampleResult fresh = sample_poisson(detail, mask, params, 9);
  std::vector<SampleResult> reused;
  (void)sample_poisson(big_detail, big_mask, other);
  reused.push_back(sample_poisson(detail, mask, params, 9));  // a smaller grid than the one left clear
  reused.push_back(sample_poisson(detail, mask, params, 9));  // the same grid again
  (void)sample_poisson(big_detail, big_mask, one_radius);
  reused.push_back(sample_poisson(detail, mask, params, 9));
  (void)sample_poisson(detail, mask, other);
  reused.push_back(sample_poisson(detail, mask, params, 9));
  release_sampler_scratch();
  reused.push_back(sample_poisson(detail, mask, params, 9));
  ASSERT_GT(fresh.seeds.size(), 100u);
  for (size_t run = 0; run < reused.size(); ++run) {
    ASSERT_EQ(reused[run].seeds.size(), fresh.seeds.size()) << "run " << run;
    for (size_t i = 0; i < fresh.seeds.size(); ++i)
      ASSERT_EQ(reused[run].seeds[i].position, fresh.seeds[i].position) << "run " << run << ", seed " << i;
  }
}

TEST(SamplePoisson, ReportCountsCandidatesAndRestarts) {
  const Image<float> detail(128, 128, 0.5f);
  const Image<uint8_t> mask = blob_mask(128, 128, 4, 8);
  SamplerParams params;
  params.k = 12;
  const SampleResult result = sample_poisson(detail, mask, params);
  EXPECT_EQ(result.report.samples, result.seeds.size());
  EXPECT_EQ(result.report.candidates, result.seeds.size() * size_t(params.k));
  EXPECT_GE(result.report.restarts, 2u);  // several disconnected blobs need several fronts
  EXPECT_GE(result.report.ms, 0.0);
}

TEST(SamplePoisson, WithoutGapFillingOnlyOneRegionIsReached) {
  Image<uint8_t> mask(200, 100, 0);
  for (int y = 20; y < 80; ++y)
    for (int x = 0; x < 200; ++x)
      if (x < 60 || x > 140) mask(x, y) = 1;  // two regions 80 px apart
  SamplerParams params;
  params.fill_gaps = false;
  const SampleResult one = sample_poisson(Image<float>(200, 100, 0.5f), mask, params);
  bool left = false, right = false;
  for (const Seed& s : one.seeds) (s.position.x < 100.0f ? left : right) = true;
  EXPECT_NE(left, right);
  params.fill_gaps = true;
  const SampleResult both = sample_poisson(Image<float>(200, 100, 0.5f), mask, params);
  left = right = false;
  for (const Seed& s : both.seeds) (s.position.x < 100.0f ? left : right) = true;
  EXPECT_TRUE(left && right);
}

TEST(SamplePoisson, NanDetailCountsAsZero) {
  Image<float> detail(80, 80, std::numeric_limits<float>::quiet_NaN());
  SamplerParams params;
  const SampleResult result = sample_poisson(detail, Image<uint8_t>(80, 80, 1), params);
  ASSERT_FALSE(result.seeds.empty());
  for (const Seed& s : result.seeds) {
    EXPECT_EQ(s.radius, params.r_max);
    EXPECT_EQ(s.detail, 0.0f);
  }
}

TEST(SamplePoisson, EmptyMaskGivesNoSamples) {
  const SampleResult result = sample_poisson(Image<float>(64, 64, 1.0f), Image<uint8_t>(64, 64, 0));
  EXPECT_TRUE(result.seeds.empty());
  EXPECT_TRUE(sample_poisson(Image<float>(), Image<uint8_t>()).seeds.empty());
}

TEST(SamplePoisson, RejectsBadParameters) {
  const Image<float> detail(16, 16, 0.5f);
  const Image<uint8_t> mask(16, 16, 1);
  SamplerParams p;
  p.r_min = 0.0f;
  EXPECT_THROW(sample_poisson(detail, mask, p), InputError);
  p = {};
  p.r_max = 1.0f;
  EXPECT_THROW(sample_poisson(detail, mask, p), InputError);
  p = {};
  p.k = 0;
  EXPECT_THROW(sample_poisson(detail, mask, p), InputError);
  p = {};
  p.background_radius = 1.0f;
  EXPECT_THROW(sample_poisson(detail, mask, p), InputError);
  p = {};
  p.r_max = 65.0f * p.r_min;
  EXPECT_THROW(sample_poisson(detail, mask, p), InputError);
  p.r_max = 64.0f * p.r_min;
  EXPECT_NO_THROW(sample_poisson(detail, mask, p));
  EXPECT_THROW(sample_poisson(detail, Image<uint8_t>(8, 16, 1)), InputError);
}

}  // namespace
}  // namespace relievo
