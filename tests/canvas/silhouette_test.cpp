// Silhouette pixels: coverage boundary, object boundaries, depth discontinuities.
#include "canvas/silhouette.h"

#include <gtest/gtest.h>

namespace relievo {
namespace {

TEST(Silhouette, CoverageBoundaryIsMarkedInteriorIsNot) {
  Image<int32_t> id(12, 10, -1);
  Image<float> depth(12, 10, 5.0f);
  for (int y = 2; y < 8; ++y)
    for (int x = 3; x < 9; ++x) id(x, y) = 0;
  const Image<uint8_t> s = silhouette_pixels(id, depth);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 12; ++x) {
      const bool inside = x >= 3 && x < 9 && y >= 2 && y < 8;
      const bool rim = inside && (x == 3 || x == 8 || y == 2 || y == 7);
      EXPECT_EQ(s(x, y), rim ? 1 : 0) << x << "," << y;
    }
}

TEST(Silhouette, DepthJumpMarksOnlyTheNearSideAndSlopesAreIgnored) {
  Image<int32_t> id(20, 6, 0);
  Image<float> depth(20, 6);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 20; ++x) depth(x, y) = x < 10 ? 4.0f + 0.01f * float(x) : 6.0f + 0.01f * float(x);
  SilhouetteParams params;
  params.depth_discontinuity = 0.05f;
  const Image<uint8_t> s = silhouette_pixels(id, depth, params);
  for (int y = 1; y < 5; ++y) {
    EXPECT_EQ(s(9, y), 1);
    EXPECT_EQ(s(10, y), 0);
    for (int x = 1; x < 19; ++x)
      if (x != 9) {
        EXPECT_EQ(s(x, y), 0) << x << "," << y;
      }
  }
  // The canvas border counts as background.
  EXPECT_EQ(s(0, 3), 1);
  EXPECT_EQ(s(19, 3), 1);
}

TEST(Silhouette, ObjectBoundaryAtEqualDepthMarksBothSides) {
  Image<int32_t> id(8, 8, 0);
  Image<float> depth(8, 8, 3.0f);
  for (int y = 0; y < 8; ++y)
    for (int x = 4; x < 8; ++x) id(x, y) = 1;
  const Image<uint8_t> s = silhouette_pixels(id, depth);
  EXPECT_EQ(s(3, 4), 1);
  EXPECT_EQ(s(4, 4), 1);
  EXPECT_EQ(s(2, 4), 0);
  EXPECT_EQ(s(5, 4), 0);
}

}  // namespace
}  // namespace relievo
