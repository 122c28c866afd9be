// The sampler's AVX-512 kernels against their portable loops, bit for bit: the samples must not depend on
// the instruction set. Where the processor lacks AVX-512 both sides run the portable loops.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "strokes/sampler_avx512.h"
#include "strokes/sampler_kernels.h"

namespace relievo {
namespace {

using sampler_detail::RadiusImage;
using sampler_detail::Throw;

// Bit patterns, so that -0 and 0 or two NaNs are not taken for equal.
std::vector<uint32_t> bits_of(const std::vector<float>& values) {
  std::vector<uint32_t> bits(values.size());
  for (size_t i = 0; i < values.size(); ++i) bits[i] = std::bit_cast<uint32_t>(values[i]);
  return bits;
}

TEST(SamplerKernels, ThrowGivesTheSameCandidatesOnEveryInstructionSet) {
  std::mt19937 random(17);
  std::vector<float> dir_x(4096), dir_y(4096);
  for (size_t i = 0; i < dir_x.size(); ++i) {
    const double a = 2.0 * std::numbers::pi * (double(i) + 0.5) / 4096.0;
    dir_x[i] = float(std::cos(a));
    dir_y[i] = float(std::sin(a));
  }
  // A 96×80 radius image padded by 20 px, with unsamplable pixels (-1) here and there.
  const int width = 96, height = 80, border = 20, stride = width + 2 * border;
  std::vector<float> radius(size_t(stride) * size_t(height + 2 * border));
  std::uniform_real_distribution<float> value(0.5f, 9.0f), unit(0.0f, 1.0f);
  for (float& r : radius) r = unit(random) < 0.1f ? -1.0f : value(random);
  const RadiusImage image{radius.data(), stride, border};
  for (int round = 0; round < 200; ++round) {
    const size_t count = round % 2 == 0 ? 32 : 64;
    const Throw parent{unit(random) * float(width), unit(random) * float(height), 0.5f + 8.5f * unit(random),
                       uint32_t(random())};
    std::vector<float> a(4 * count), b(4 * count);
    const float largest_a = sampler_detail::throw_candidates(parent, image, dir_x.data(), dir_y.data(), count,
                                                             a.data(), a.data() + count, a.data() + 2 * count,
                                                             a.data() + 3 * count);
    const float largest_b = sampler_detail::throw_candidates_portable(
        parent, image, dir_x.data(), dir_y.data(), count, b.data(), b.data() + count, b.data() + 2 * count,
        b.data() + 3 * count);
    ASSERT_EQ(bits_of(a), bits_of(b)) << "round " << round;
    ASSERT_EQ(std::bit_cast<uint32_t>(largest_a), std::bit_cast<uint32_t>(largest_b));
  }
}

TEST(SamplerKernels, SurvivingLanesAreTheCandidatesOnCanvasWithNoPointInTheirDisk) {
  std::mt19937 random(21);
  std::uniform_real_distribution<float> coordinate(0.0f, 40.0f), unit(0.0f, 1.0f);
  constexpr size_t lanes = sampler_detail::kLanes;
  for (size_t n = 0; n <= 50; ++n) {
    std::vector<float> cx(lanes), cy(lanes), cr(lanes), cr2(lanes), qx(n), qy(n);
    for (size_t t = 0; t < lanes; ++t) {
      cx[t] = coordinate(random);
      cy[t] = coordinate(random);
      cr[t] = unit(random) < 0.15f ? -1.0f : 0.5f + 6.0f * unit(random);  // some off the samplable pixels
      cr2[t] = cr[t] * cr[t];
    }
    for (size_t j = 0; j < n; ++j) {
      qx[j] = coordinate(random);
      qy[j] = coordinate(random);
    }
    uint32_t expected = 0;
    for (size_t t = 0; t < lanes; ++t) {
      bool clear = cr[t] > 0.0f;
      for (size_t j = 0; j < n; ++j) {
        const float dx = cx[t] - qx[j], dy = cy[t] - qy[j];
        clear = clear && !(dx * dx + dy * dy < cr2[t]);
      }
      expected |= uint32_t(clear) << t;
    }
    EXPECT_EQ(sampler_detail::surviving_lanes(cx.data(), cy.data(), cr.data(), cr2.data(), qx.data(), qy.data(), n),
              expected)
        << "n = " << n;
    EXPECT_EQ(sampler_detail::surviving_lanes_portable(cx.data(), cy.data(), cr.data(), cr2.data(), qx.data(),
                                                       qy.data(), n),
              expected)
        << "n = " << n;
  }
}

TEST(SamplerKernels, KeepNearKeepsTheSamePointsInOrderOnEveryInstructionSet) {
  std::mt19937 random(18);
  std::uniform_real_distribution<float> coordinate(0.0f, 60.0f), unit(0.0f, 1.0f);
  for (size_t n = 0; n <= 70; ++n) {
    std::vector<float> x(n + 16), y(n + 16);
    for (size_t j = 0; j < n; ++j) {
      const bool empty = unit(random) < 0.3f;  // the grids' far-away empty slots
      x[j] = empty ? -1.0e7f : coordinate(random);
      y[j] = empty ? -1.0e7f : coordinate(random);
    }
    const float cx = coordinate(random), cy = coordinate(random), rho = 5.0f + 20.0f * unit(random);
    std::vector<float> expected_x, expected_y;
    for (size_t j = 0; j < n; ++j) {
      const float dx = x[j] - cx, dy = y[j] - cy;
      if (dx * dx + dy * dy < rho * rho) {
        expected_x.push_back(x[j]);
        expected_y.push_back(y[j]);
      }
    }
    std::vector<float> ax = x, ay = y, bx = x, by = y;
    const size_t kept_a = sampler_detail::keep_near(ax.data(), ay.data(), n, cx, cy, rho);
    const size_t kept_b = sampler_detail::keep_near_portable(bx.data(), by.data(), n, cx, cy, rho);
    ASSERT_EQ(kept_a, expected_x.size()) << "n = " << n;
    ASSERT_EQ(kept_b, expected_x.size()) << "n = " << n;
    ax.resize(kept_a);
    ay.resize(kept_a);
    bx.resize(kept_b);
    by.resize(kept_b);
    EXPECT_EQ(ax, expected_x);
    EXPECT_EQ(ay, expected_y);
    EXPECT_EQ(bx, expected_x);
    EXPECT_EQ(by, expected_y);
  }
}

TEST(SamplerKernels, CollectCellsKeepsThePointsInTheDiskAndListsOverflowedCells) {
  std::mt19937 random(19);
  std::uniform_real_distribution<float> coordinate(0.0f, 80.0f), unit(0.0f, 1.0f);
  constexpr size_t slots = sampler_detail::kCellSlots;
  const size_t stride = 12, rows_total = 10;
  for (int round = 0; round < 100; ++round) {
    // Cells filled with random points (slots past a cell's count hold garbage, NaN included); some cells
    // overflowed.
    std::vector<float> cells(2 * slots * stride * rows_total);
    std::vector<uint8_t> counts(stride * rows_total);
    for (float& v : cells) v = unit(random) < 0.05f ? std::nanf("") : coordinate(random);
    for (uint8_t& c : counts) c = uint8_t(unit(random) < 0.08f ? slots + 1 : size_t(unit(random) * float(slots + 1)));
    sampler_detail::CellBox box{cells.data(), counts.data(), 0, stride, 0, 0};
    box.rows = 1 + round % 6;
    box.cols = 1 + (round / 6) % 7;
    box.first = size_t(round % 3) * stride + size_t(round % 5);
    const float x = coordinate(random), y = coordinate(random), rho = 3.0f + 30.0f * unit(random);
    std::vector<float> expected_x, expected_y;
    std::vector<size_t> expected_overflowed;
    for (int row = 0; row < box.rows; ++row)
      for (int col = 0; col < box.cols; ++col) {
        const size_t at = box.first + size_t(row) * stride + size_t(col);
        if (counts[at] > slots) {
          expected_overflowed.push_back(at);
          continue;
        }
        for (size_t slot = 0; slot < counts[at]; ++slot) {
          const float px = cells[2 * slots * at + slot], py = cells[2 * slots * at + slots + slot];
          const float dx = px - x, dy = py - y;
          if (dx * dx + dy * dy < rho * rho) {
            expected_x.push_back(px);
            expected_y.push_back(py);
          }
        }
      }
    for (const bool wide : {true, false}) {
      std::vector<float> near_x(box.rows * box.cols * slots + slots), near_y(near_x.size());
      std::vector<size_t> overflowed(size_t(box.rows * box.cols));
      const sampler_detail::Collected got =
          wide ? sampler_detail::collect_cells(box, x, y, rho, near_x.data(), near_y.data(), overflowed.data())
               : sampler_detail::collect_cells_portable(box, x, y, rho, near_x.data(), near_y.data(),
                                                        overflowed.data());
      ASSERT_EQ(got.points, expected_x.size()) << "round " << round << (wide ? " dispatched" : " portable");
      ASSERT_EQ(got.overflowed, expected_overflowed.size());
      near_x.resize(got.points);
      near_y.resize(got.points);
      overflowed.resize(got.overflowed);
      EXPECT_EQ(near_x, expected_x);
      EXPECT_EQ(near_y, expected_y);
      EXPECT_EQ(overflowed, expected_overflowed);
    }
  }
}

TEST(SamplerKernels, ClearDisksClearsThePixelCentresInsideEachDisk) {
  std::mt19937 random(20);
  const int width = 150, height = 110;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<Seed> seeds;
  for (int i = 0; i < 300; ++i) {
    // Radii up to 40 px: rows longer than 32 pixels take the long path. Some disks hang over the edges.
    const float r = i % 10 == 0 ? 17.0f + 23.0f * unit(random) : 0.3f + 8.0f * unit(random);
    seeds.push_back(Seed{{-5.0f + unit(random) * float(width + 10), -5.0f + unit(random) * float(height + 10)}, r, 0.0f});
  }
  // The rows of a disk as the header defines them, pixel by pixel.
  std::vector<uint8_t> expected(size_t(width) * size_t(height), 1);
  for (const Seed& s : seeds)
    for (int y = 0; y < height; ++y) {
      const float dy = float(y) + 0.5f - s.position.y;
      if (float(y) < std::ceil(s.position.y - s.radius - 0.5f) || float(y) > std::floor(s.position.y + s.radius - 0.5f))
        continue;
      const float half = std::sqrt(std::max(s.radius * s.radius - dy * dy, 0.0f));
      for (int x = 0; x < width; ++x)
        if (float(x) >= std::ceil(s.position.x - half - 0.5f) && float(x) <= std::floor(s.position.x + half - 0.5f))
          expected[size_t(y) * size_t(width) + size_t(x)] = 0;
    }
  for (const bool wide : {true, false}) {
    std::vector<uint8_t> open(expected.size() + 32, 1);
    if (wide)
      sampler_detail::clear_disks(open.data(), width, height, seeds.data(), seeds.size());
    else
      sampler_detail::clear_disks_portable(open.data(), width, height, seeds.data(), seeds.size());
    for (size_t i = expected.size(); i < open.size(); ++i) EXPECT_EQ(open[i], 1) << "wrote past the map";
    open.resize(expected.size());
    EXPECT_EQ(open, expected) << (wide ? "dispatched" : "portable");
  }
}

TEST(SamplerKernels, ReportsWhetherTheAvx512KernelsRun) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  EXPECT_EQ(sampler_detail::has_avx512(), bool(__builtin_cpu_supports("avx512f")) &&
                                              bool(__builtin_cpu_supports("avx512vl")) &&
                                              bool(__builtin_cpu_supports("avx512bw")));
#else
  EXPECT_FALSE(sampler_detail::has_avx512());
#endif
  if (!sampler_detail::has_avx512()) GTEST_SKIP() << "no AVX-512 here: both sides ran the portable loops";
}

}  // namespace
}  // namespace relievo
