// The line layout: the stepping technique spreads neighbouring level-0 lines by σ·d̄′ of accumulated image
// distance Σ ρ̄·δ, whatever ρ̄ does between them, and fillers halve each gap in image distance.
#include <gtest/gtest.h>

#include <cmath>

#include "penink/line_layout.h"

namespace relievo {
namespace {

// A table over s in [0, 1] with ρ̄(s) = 100 + 900·s (pixels per uv unit): lines crowd where it stretches.
StretchTable ramp() {
  StretchTable table;
  table.s_min = 0.0f;
  table.bin = 1.0f / 4096.0f;
  for (int k = 0; k < 4096; ++k) table.rho_bar.push_back(100.0f + 900.0f * (float(k) + 0.5f) / 4096.0f);
  table.rho_mean = 550.0;
  table.pixels = 4096;
  return table;
}

// ∫ ρ̄ ds from a to b.
double image_distance(float a, float b) {
  const auto f = [](double s) { return 100.0 * s + 450.0 * s * s; };
  return f(b) - f(a);
}

TEST(PeninkLineLayout, SteppingSpreadsLevelZeroLinesBySigmaTimesTheSpacing) {
  LayoutParams params;
  params.spacing = 3.0f;
  params.spreading = 4.0f;
  const std::vector<HatchLine> lines = layout_lines(ramp(), 0, params);
  std::vector<float> level0;
  for (const HatchLine& line : lines)
    if (line.level == 0) level0.push_back(line.offset);
  ASSERT_GT(level0.size(), 40u);
  for (size_t i = 0; i + 2 < level0.size(); ++i)  // the last gap is cut by the end of the range
    EXPECT_NEAR(image_distance(level0[i], level0[i + 1]), 12.0, 0.12) << i;
  // Sorted, and every filler level lies halfway (in image distance) between its neighbours of lower levels.
  for (size_t i = 0; i + 1 < lines.size(); ++i) EXPECT_LT(lines[i].offset, lines[i + 1].offset);
  for (size_t i = 1; i + 1 < lines.size(); ++i)
    if (lines[i].level == 2) {
      EXPECT_LT(lines[i - 1].level, 2);
      EXPECT_LT(lines[i + 1].level, 2);
      EXPECT_NEAR(image_distance(lines[i - 1].offset, lines[i].offset), 3.0, 0.05);
      EXPECT_NEAR(image_distance(lines[i].offset, lines[i + 1].offset), 3.0, 0.05);
    }
}

TEST(PeninkLineLayout, ConstantLayoutIsEvenInTheParameter) {
  LayoutParams params;
  params.spacing = 5.5f;
  params.constant = true;
  const std::vector<HatchLine> lines = layout_lines(ramp(), 0, params);
  ASSERT_GT(lines.size(), 50u);
  for (size_t i = 0; i + 1 < lines.size(); ++i) {
    EXPECT_EQ(lines[i].level, 0);
    EXPECT_NEAR(lines[i + 1].offset - lines[i].offset, 0.01f, 1e-5f);  // d̄′ / mean ρ
  }
}

}  // namespace
}  // namespace relievo
