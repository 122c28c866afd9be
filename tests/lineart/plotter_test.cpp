// The plotter plan: over-painting by white bands resolved into the visible black, widths as pen passes,
// and the pen order.
#include "vector/plotter.h"

#include <gtest/gtest.h>

namespace relievo {
namespace {

StrokePath horizontal(float y, float width, float x0 = 0.0f, float x1 = 100.0f) {
  StrokePath s;
  for (float x = x0; x <= x1 + 1e-3f; x += 2.0f) {
    s.points.push_back({x, y});
    s.widths.push_back(width);
  }
  return s;
}

TEST(LineartPlotter, LaterWhiteBandsCutTheBlackUnderThem) {
  // Core 4 wide at y = 10; a later stroke at y = 14 with a band 6 wide covers y in [11, 17]: the first
  // core keeps [8, 11], 3 wide, centred at 9.5. A third stroke's band right over the second hides it.
  const std::vector<PaintedStroke> painted = {{horizontal(10.0f, 4.0f), 6.0f},
                                              {horizontal(14.0f, 2.0f), 6.0f},
                                              {horizontal(14.0f, 1.0f, 0.0f, 50.0f), 6.0f}};
  const std::vector<StrokePath> visible = visible_black(painted);
  float first_width = 0.0f, first_y = 0.0f;
  size_t pieces_at_14 = 0;
  for (const StrokePath& s : visible) {
    if (std::abs(s.points[0].y - 9.5f) < 0.01f) first_width = s.widths[0], first_y = s.points[0].y;
    if (std::abs(s.points[0].y - 14.0f) < 0.01f) ++pieces_at_14;
    if (std::abs(s.points[0].y - 14.0f) < 0.01f && std::abs(s.widths[0] - 2.0f) < 0.01f) {
      EXPECT_GE(s.points.front().x, 50.0f - 2.0f)
          << "the part of the second stroke under the third is hidden";
    }
  }
  EXPECT_NEAR(first_width, 3.0f, 1e-3f);
  EXPECT_NEAR(first_y, 9.5f, 1e-3f);
  EXPECT_GE(pieces_at_14, 2u);  // the second stroke's right half and the third's core
}

TEST(LineartPlotter, WidthsBecomeParallelPasses) {
  const std::vector<std::vector<glm::vec2>> passes = pen_passes({horizontal(10.0f, 1.0f)}, 0.3f);
  ASSERT_EQ(passes.size(), 4u);                                         // ⌈1 / 0.3⌉
  EXPECT_NEAR(passes.front()[0].y - passes.back()[0].y, -0.7f, 1e-4f);  // outer passes touch the edges
}

TEST(LineartPlotter, PenOrderKeepsEveryPathAndTravelsLess) {
  std::vector<std::vector<glm::vec2>> paths;
  for (int i = 0; i < 20; ++i) {
    const float y = float((i * 7) % 20) * 5.0f;  // scrambled rows
    paths.push_back({{0.0f, y}, {100.0f, y}});
  }
  const PenPlan plan = plan_pen_order(paths);
  ASSERT_EQ(plan.paths.size(), paths.size());
  EXPECT_NEAR(plan.pen_down, 2000.0, 1e-3);
  EXPECT_LT(plan.pen_up_after, 0.5 * plan.pen_up_before);
}

}  // namespace
}  // namespace relievo
