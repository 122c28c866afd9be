#include "relief/contour.h"

#include <gtest/gtest.h>

#include <cmath>

#include "relief/polygon.h"

namespace relievo {

namespace {

// f = R − |p − c| on a w × h node grid.
Image<float> disc_field(int w, int h, glm::vec2 c, float r) {
  Image<float> f(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) f(i, j) = r - glm::distance(glm::vec2(float(i), float(j)), c);
  return f;
}

}  // namespace

TEST(Contour, DiscGivesOneCounterClockwiseLoopOnTheCircle) {
  const glm::vec2 c(20.3f, 18.7f);
  const auto loops = contour_loops(disc_field(40, 40, c, 10.0f));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_GT(signed_area2(loops[0]), 0.0);
  for (const glm::vec2& p : loops[0]) EXPECT_NEAR(glm::distance(p, c), 10.0f, 0.05f);  // sub-pixel
  EXPECT_NEAR(0.5 * signed_area2(loops[0]), 3.14159265 * 100.0, 3.0);
}

TEST(Contour, RingGivesAnOuterLoopAndAClockwiseHole) {
  Image<float> f(50, 50);
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 50; ++i)
      f(i, j) = 5.0f - std::abs(glm::distance(glm::vec2(float(i), float(j)), glm::vec2(25.0f)) - 14.0f);
  const auto loops = contour_loops(f);
  ASSERT_EQ(loops.size(), 2u);
  const double a0 = signed_area2(loops[0]), a1 = signed_area2(loops[1]);
  EXPECT_LT(a0 * a1, 0.0);  // opposite orientations
  EXPECT_NEAR(0.5 * std::max(a0, a1), 3.14159265 * 19.0 * 19.0, 8.0);
  EXPECT_NEAR(0.5 * std::min(a0, a1), -3.14159265 * 9.0 * 9.0, 6.0);
}

TEST(Contour, InsideTouchingTheGridBorderStillCloses) {
  Image<float> f(4, 3, 1.0f);  // all inside: the virtual outside border closes it
  const auto loops = contour_loops(f);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_GT(signed_area2(loops[0]), 0.0);
}

TEST(Contour, SaddlesFollowTheCentreValue) {
  // Two diagonal inside nodes: joined when the square's mean is positive, separate otherwise.
  Image<float> joined(2, 2), apart(2, 2);
  joined(0, 0) = joined(1, 1) = 1.0f;
  joined(1, 0) = joined(0, 1) = -0.5f;
  apart(0, 0) = apart(1, 1) = 0.5f;
  apart(1, 0) = apart(0, 1) = -1.0f;
  EXPECT_EQ(contour_loops(joined).size(), 1u);
  EXPECT_EQ(contour_loops(apart).size(), 2u);
  Image<float> empty(3, 3, -1.0f);
  EXPECT_TRUE(contour_loops(empty).empty());
}

}  // namespace relievo
