// sample_poisson against a plain implementation of the algorithm and random stream its header documents:
// every candidate tested against every sample so far, no grids, no vectorisation. Equal seeds, bit for
// bit, show that the grids, the vectorised conflict tests and the dense-region screen are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "random_fields.h"
#include "strokes/poisson_sampler.h"
#include "strokes/sampler_kernels.h"

namespace relievo {
namespace {

class ReferenceSampler {
 public:
  ReferenceSampler(const Image<float>& detail, const Image<uint8_t>& mask, const SamplerParams& params,
                   uint64_t seed)
      : detail_(detail), mask_(mask), params_(params), rng_(seed, 0x5eed) {
    cell_ = params.r_min / std::numbers::sqrt2_v<float>;
    inv_cell_ = 1.0f / cell_;
    tile_shift_ = sampler_detail::tile_shift(cell_);
  }

  std::vector<Seed> run() {
    const int w = detail_.width, h = detail_.height;
    bool started = false;
    for (int attempt = 0; attempt < 64 && !started; ++attempt) {
      const float x = rng_.uniform() * float(w), y = rng_.uniform() * float(h);
      if (try_insert(x, y)) {
        front();
        started = true;
      }
    }
    if (!params_.fill_gaps) {
      for (int i = 0; i < w * h && !started; ++i)
        if (try_insert(float(i % w) + 0.5f, float(i / w) + 0.5f)) {
          front();
          started = true;
        }
      return seeds_;
    }
    std::vector<uint8_t> open(size_t(w) * size_t(h));
    for (size_t i = 0; i < open.size(); ++i)
      open[i] = params_.background_radius > 0.0f || mask_.pixels[i] != 0;
    size_t painted = 0;
    const auto paint_new = [&] {
      for (; painted < seeds_.size(); ++painted) paint(seeds_[painted], open);
    };
    paint_new();
    for (size_t i = 0; i < open.size(); ++i) {
      if (open[i] == 0) continue;
      const float x = float(i % size_t(w)) + rng_.uniform(0.25f, 0.75f);
      const float y = float(i / size_t(w)) + rng_.uniform(0.25f, 0.75f);
      open[i] = 0;
      if (try_insert(x, y)) {
        front();
        paint_new();
      }
    }
    return seeds_;
  }

 private:
  float radius(float x, float y) const {
    const float fx = std::floor(x), fy = std::floor(y);
    if (!(fx >= 0.0f && fy >= 0.0f && fx < float(detail_.width) && fy < float(detail_.height))) return -1.0f;
    const int px = int(fx), py = int(fy);
    if (mask_(px, py) != 0) return sample_radius(detail_(px, py), params_);
    return params_.background_radius > 0.0f ? params_.background_radius : -1.0f;
  }

  bool try_insert(float x, float y) {
    const float r = radius(x, y);
    if (r <= 0.0f) return false;
    for (const Seed& q : seeds_) {
      const float dx = q.position.x - x, dy = q.position.y - y;
      if (dx * dx + dy * dy < r * r) return false;
    }
    const int col = int(x * inv_cell_), row = int(y * inv_cell_);
    if (!cells_.insert({col, row}).second) return false;
    active_[{row >> tile_shift_, col >> tile_shift_}].push_back(uint32_t(seeds_.size()));
    const int px = int(x), py = int(y);
    seeds_.push_back(Seed{{x, y}, r, clamp_detail(detail_(px, py))});
    return true;
  }

  // Parents come from one tile's list until it is empty, then from the first tile in raster order that
  // has active samples.
  void front() {
    auto tile = active_.end();
    while (true) {
      if (tile == active_.end() || tile->second.empty()) {
        std::erase_if(active_, [](const auto& entry) { return entry.second.empty(); });
        if (active_.empty()) return;
        tile = active_.begin();
      }
      std::vector<uint32_t>& list = tile->second;
      const size_t pick = rng_.below(uint32_t(list.size()));
      const Seed parent = seeds_[list[pick]];
      list[pick] = list.back();
      list.pop_back();
      const uint32_t key = rng_.next();
      for (int t = 0; t < params_.k; ++t) {
        const uint32_t bits = sampler_detail::candidate_bits(key, uint32_t(t));
        const double angle = 2.0 * std::numbers::pi * (double(bits >> 20) + 0.5) / 4096.0;
        const float dx = float(std::cos(angle)), dy = float(std::sin(angle));
        const float distance = parent.radius * (1.0f + float(bits & 0xfffffu) * (1.0f / 1048576.0f));
        try_insert(parent.position.x + dx * distance, parent.position.y + dy * distance);
      }
    }
  }

  // Clears the pixels whose centres lie inside the seed's disk.
  void paint(const Seed& s, std::vector<uint8_t>& open) const {
    const int w = detail_.width, h = detail_.height;
    const float r = s.radius;
    const int y0 = std::max(0, int(std::ceil(s.position.y - r - 0.5f)));
    const int y1 = std::min(h - 1, int(std::floor(s.position.y + r - 0.5f)));
    for (int y = y0; y <= y1; ++y) {
      const float dy = float(y) + 0.5f - s.position.y;
      const float half = std::sqrt(std::max(r * r - dy * dy, 0.0f));
      const int x0 = std::max(0, int(std::ceil(s.position.x - half - 0.5f)));
      const int x1 = std::min(w - 1, int(std::floor(s.position.x + half - 0.5f)));
      for (int x = x0; x <= x1; ++x) open[size_t(y) * size_t(w) + size_t(x)] = 0;
    }
  }

  const Image<float>& detail_;
  const Image<uint8_t>& mask_;
  const SamplerParams& params_;
  Rng rng_;
  float cell_ = 1.0f, inv_cell_ = 1.0f;
  std::vector<Seed> seeds_;
  int tile_shift_ = 0;
  std::map<std::pair<int, int>, std::vector<uint32_t>> active_;  // per tile (row, column)
  std::set<std::pair<int, int>> cells_;
};

void expect_same_as_reference(const Image<float>& detail, const Image<uint8_t>& mask,
                              const SamplerParams& params, uint64_t seed) {
  const std::vector<Seed> expected = ReferenceSampler(detail, mask, params, seed).run();
  const std::vector<Seed> actual = sample_poisson(detail, mask, params, seed).seeds;
  ASSERT_GT(expected.size(), 100u);
  ASSERT_EQ(actual.size(), expected.size());
  size_t differing = 0;
  for (size_t i = 0; i < actual.size(); ++i)
    differing += actual[i].position != expected[i].position || actual[i].radius != expected[i].radius ||
                 actual[i].detail != expected[i].detail;
  EXPECT_EQ(differing, 0u);
}

SamplerParams params_of(float r_min, float r_max, int k) {
  SamplerParams params;
  params.r_min = r_min;
  params.r_max = r_max;
  params.k = k;
  return params;
}

TEST(PoissonReference, SmoothFieldOnBlobs) {
  expect_same_as_reference(test::smooth_random_field(200, 150, 21), test::blob_mask(200, 150, 21, 12),
                           params_of(1.0f, 6.0f, 30), 4);
}

TEST(PoissonReference, NoiseWithNaNsAndOneRadius) {
  Image<float> detail = test::noise_field(96, 80, 22);
  for (size_t i = 0; i < detail.pixels.size(); i += 37)
    detail.pixels[i] = std::numeric_limits<float>::quiet_NaN();
  expect_same_as_reference(detail, Image<uint8_t>(96, 80, 1), params_of(2.0f, 2.0f, 7), 5);
}

TEST(PoissonReference, BackgroundStrokesAndMoreCandidatesThanOneBatch) {
  SamplerParams params = params_of(1.0f, 4.0f, 45);
  params.background_radius = 5.0f;
  expect_same_as_reference(test::smooth_random_field(100, 70, 23), test::blob_mask(100, 70, 23, 4), params, 6);
}

TEST(PoissonReference, WideRadiusRangeWithoutGapFilling) {
  SamplerParams params = params_of(0.75f, 12.0f, 30);
  params.fill_gaps = false;
  expect_same_as_reference(test::smooth_random_field(160, 140, 24), Image<uint8_t>(160, 140, 1), params, 7);
}

TEST(PoissonReference, LargestRadiusRatio) {
  expect_same_as_reference(test::smooth_random_field(220, 180, 25), Image<uint8_t>(220, 180, 1),
                           params_of(0.5f, 32.0f, 30), 8);
}

TEST(PoissonReference, SingleCandidatePerThrow) {
  expect_same_as_reference(test::smooth_random_field(150, 150, 26), test::blob_mask(150, 150, 26, 12),
                           params_of(1.0f, 5.0f, 1), 9);
}

}  // namespace
}  // namespace relievo
