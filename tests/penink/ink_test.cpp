// Ink marks: strokes thinner than the pen's minimum become dashes of that width carrying the same ink per
// length; stipples put down the ink of the stroke they replace; the variation is seeded.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "penink/ink.h"

namespace relievo {
namespace {

std::vector<InkSample> straight(float length, float thickness) {
  std::vector<InkSample> samples;
  for (float x = 0.0f; x <= length; x += 4.0f) samples.push_back({{x, 10.0f}, thickness});
  return samples;
}

double ink_area(const std::vector<StrokePath>& strokes) {
  double area = 0.0;
  for (const StrokePath& s : strokes)
    for (size_t i = 0; i + 1 < s.points.size(); ++i)
      area += glm::length(s.points[i + 1] - s.points[i]) * 0.5 * (s.widths[i] + s.widths[i + 1]);
  return area;
}

TEST(PeninkInk, ThinStrokesAreDashedWithTheSameInk) {
  InkStyle style;
  style.thickness_jitter = 0.0f;
  style.waviness = 0.0f;
  style.thickness_min = 0.8f;
  style.dash_period = 6.37f;  // not a whole number of the 1-pixel samples, as along a real path
  Rng rng(3);
  const std::vector<StrokePath> dashes = ink_strokes(straight(400.0f, 0.3f), style, rng);
  EXPECT_GT(dashes.size(), 40u);
  for (const StrokePath& d : dashes)
    for (float w : d.widths) EXPECT_FLOAT_EQ(w, 0.8f);
  EXPECT_NEAR(ink_area(dashes), 400.0 * 0.3, 0.1 * 400.0 * 0.3);
  const std::vector<StrokePath> solid = ink_strokes(straight(400.0f, 1.2f), style, rng);
  ASSERT_EQ(solid.size(), 1u);
  EXPECT_NEAR(ink_area(solid), 400.0 * 1.2, 1.0);
}

TEST(PeninkInk, StipplesPutDownTheInkOfTheirStroke) {
  StippleStyle style;
  style.diameter = 2.0f;
  Rng rng(5);
  const std::vector<InkPolygon> dots = stipples(straight(4000.0f, 0.5f), style, rng);
  const double dot_area = 0.25 * std::numbers::pi * 4.0;
  EXPECT_NEAR(double(dots.size()) * dot_area, 4000.0 * 0.5, 0.1 * 4000.0 * 0.5);
  for (const InkPolygon& dot : dots) EXPECT_EQ(dot.points.size(), 10u);
}

TEST(PeninkInk, TheVariationIsSeeded) {
  const InkStyle style;
  Rng a(9), b(9), c(10);
  const std::vector<StrokePath> sa = ink_strokes(straight(300.0f, 1.0f), style, a);
  const std::vector<StrokePath> sb = ink_strokes(straight(300.0f, 1.0f), style, b);
  const std::vector<StrokePath> sc = ink_strokes(straight(300.0f, 1.0f), style, c);
  ASSERT_EQ(sa.size(), 1u);
  EXPECT_EQ(sa[0].points, sb[0].points);
  EXPECT_NE(sa[0].points, sc[0].points);
  float lo = 1e9f, hi = 0.0f;  // thickness varies, course waves
  for (float w : sa[0].widths) lo = std::min(lo, w), hi = std::max(hi, w);
  EXPECT_GT(hi - lo, 0.1f);
}

}  // namespace
}  // namespace relievo
