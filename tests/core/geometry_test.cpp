// orient: the sign tells the turn, and the value is twice the triangle's signed area.
#include "core/geometry.h"

#include <gtest/gtest.h>

namespace relievo {

TEST(Orient, SignFollowsTheTurn) {
  const glm::dvec2 a(0.0, 0.0), b(2.0, 0.0), c(0.0, 3.0);
  EXPECT_DOUBLE_EQ(orient(a, b, c), 6.0);  // counter-clockwise: + twice the area 3
  EXPECT_DOUBLE_EQ(orient(a, c, b), -6.0);
  // Cyclic shifts keep the sign, one swap flips it.
  EXPECT_DOUBLE_EQ(orient(b, c, a), orient(a, b, c));
  EXPECT_DOUBLE_EQ(orient(b, a, c), -orient(a, b, c));
}

TEST(Orient, CollinearPointsGiveZero) {
  EXPECT_EQ(orient({0.0, 0.0}, {1.0, 1.0}, {5.0, 5.0}), 0.0);
  EXPECT_EQ(orient({-3.0, 2.0}, {-3.0, 7.0}, {-3.0, -1.0}), 0.0);
  EXPECT_EQ(orient({1.0, 1.0}, {1.0, 1.0}, {4.0, 9.0}), 0.0);  // repeated point
}

TEST(Orient, InvariantUnderTranslation) {
  const glm::dvec2 a(0.25, -1.5), b(3.0, 0.5), c(-1.0, 2.0), shift(128.0, -64.0);
  EXPECT_DOUBLE_EQ(orient(a + shift, b + shift, c + shift), orient(a, b, c));
}

}  // namespace relievo
