#include "form/gradient_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "form/form_shapes.h"

namespace relievo {
namespace {

// Largest over smallest non-zero pixel gradient magnitude |(x(i, j), y(i, j))|.
double magnitude_ratio(const GradientField& field) {
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  for (size_t p = 0; p < field.x.pixels.size(); ++p) {
    const double m = std::hypot(double(field.x.pixels[p]), double(field.y.pixels[p]));
    if (m == 0.0) continue;
    smallest = std::min(smallest, m);
    largest = std::max(largest, m);
  }
  return largest / smallest;
}

TEST(DepthGradients, ContinuousEdgesCarryRelativeNearnessSlopes) {
  // A ramp coming nearer to the right: depth 10 − 0.01 i, so the mean depth is that of the middle column.
  test::DepthScene scene(8, 4);
  double sum = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i) {
      scene.set(i, j, 10.0f - 0.01f * float(i), 0);
      sum += 10.0 - 0.01 * i;
    }
  const double mean_depth = sum / 32.0;
  const GradientField field = depth_gradients(scene.depth, scene.object_id, 0.05f);
  EXPECT_EQ(field.step_edges, 0u);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i) {
      if (i + 1 < 8) {
        EXPECT_NEAR(field.x(i, j), 8.0 * 0.01 / mean_depth, 1e-5);  // W · Δd / d̄, nearer = positive
        EXPECT_EQ(field.continuous_x(i, j), 1);
      } else {
        EXPECT_EQ(field.x(i, j), 0.0f);  // the edge would leave the grid
        EXPECT_EQ(field.continuous_x(i, j), 0);
      }
      EXPECT_NEAR(field.y(i, j), 0.0f, 1e-6f);
    }
}

TEST(DepthGradients, StepsObjectChangesAndTheBackgroundGetZero) {
  test::DepthScene scene(6, 1);
  scene.set(0, 0, 10.0f, 0);
  scene.set(1, 0, 10.2f, 0);  // 2 % farther: continuous
  scene.set(2, 0, 12.0f, 0);  // 18 % farther: a depth step
  scene.set(3, 0, 12.0f, 1);  // same depth, another object: a step
  // (4, 0) is background, (5, 0) covered again.
  scene.set(5, 0, 12.0f, 1);
  const GradientField field = depth_gradients(scene.depth, scene.object_id, 0.05f);
  EXPECT_LT(field.x(0, 0), 0.0f);  // receding
  EXPECT_EQ(field.continuous_x(0, 0), 1);
  for (int i = 1; i < 5; ++i) {
    EXPECT_EQ(field.x(i, 0), 0.0f) << i;
    EXPECT_EQ(field.continuous_x(i, 0), 0) << i;
  }
  EXPECT_EQ(field.step_edges,
            2u);  // the depth step and the object change; edges to the background are no steps
}

TEST(DepthGradients, ThresholdIsRelativeToDepth) {
  // The same 0.5-unit jump is a step near the camera and a continuous slope far away.
  for (const float base : {2.0f, 50.0f}) {
    test::DepthScene scene(2, 1);
    scene.set(0, 0, base, 0);
    scene.set(1, 0, base + 0.5f, 0);
    const GradientField field = depth_gradients(scene.depth, scene.object_id, 0.05f);
    EXPECT_EQ(field.continuous_x(0, 0), base > 10.0f ? 1 : 0) << base;
  }
}

TEST(CompressGradients, FollowsTheLogarithmicFormula) {
  GradientField field;
  field.x.reset(3, 1, 0.0f);
  field.y.reset(3, 1, 0.0f);
  field.x(0, 0) = 3.0f;
  field.y(0, 0) = 4.0f;  // |g| = 5
  field.x(1, 0) = 0.001f;
  compress_gradients(2.0f, &field);
  const float expected = std::log1p(2.0f * 5.0f) / 2.0f;
  EXPECT_NEAR(std::hypot(field.x(0, 0), field.y(0, 0)), expected, 1e-5f);
  EXPECT_NEAR(field.x(0, 0) / field.y(0, 0), 0.75f, 1e-6f);  // the direction is kept
  EXPECT_NEAR(field.x(1, 0), 0.001f, 1e-5f);                 // small slopes keep their value
}

TEST(CompressGradients, ReducesTheRatioOfLargestToSmallestMagnitude) {
  test::DepthScene scene(128, 128);
  test::add_hemisphere(&scene, 64.0f, 64.0f, 60.0f, 4.0f, 1.0f / 128.0f);
  const GradientField original = depth_gradients(scene.depth, scene.object_id, 0.05f);
  const double before = magnitude_ratio(original);
  double previous = before;
  for (const float alpha : {1.0f, 10.0f}) {
    GradientField compressed = original;
    compress_gradients(alpha, &compressed);
    const double after = magnitude_ratio(compressed);
    EXPECT_LT(after, previous) << "alpha " << alpha;
    previous = after;
  }
  EXPECT_LT(previous, 0.5 * before);
  GradientField unchanged = original;
  compress_gradients(0.0f, &unchanged);
  EXPECT_EQ(unchanged.x.pixels, original.x.pixels);
}

TEST(UnsharpGradients, BoostsSmallFeaturesAndLeavesCutEdgesAtZero) {
  // A gentle ramp with a one-pixel ridge in its middle column, background on the last row.
  test::DepthScene scene(41, 9);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 41; ++i) scene.set(i, j, 10.0f - 0.01f * float(i) - (i == 20 ? 0.02f : 0.0f), 0);
  GradientField field = depth_gradients(scene.depth, scene.object_id, 0.05f);
  const float ramp = field.x(5, 3), ridge_up = field.x(19, 3);
  unsharp_gradients(1.0f, 3.0f, &field);
  EXPECT_NEAR(field.x(5, 3), ramp, 0.02f * std::abs(ramp));     // far from the ridge: unchanged slope
  EXPECT_GT(field.x(19, 3) - ramp, 1.5f * (ridge_up - ramp));   // the ridge's flank is sharpened
  for (int i = 0; i < 41; ++i) EXPECT_EQ(field.y(i, 7), 0.0f);  // edges to the background stay 0
}

TEST(MaskedGaussianBlur, AveragesOnlyInsideTheMask) {
  Image<float> values(16, 16, 100.0f);
  Image<uint8_t> mask(16, 16, 0);
  for (int j = 4; j < 12; ++j)
    for (int i = 4; i < 12; ++i) {
      values(i, j) = 2.0f;
      mask(i, j) = 1;
    }
  const Image<float> blurred = masked_gaussian_blur(values, mask, 2.0f);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) EXPECT_NEAR(blurred(i, j), mask(i, j) ? 2.0f : 0.0f, 1e-5f);
}

}  // namespace
}  // namespace relievo
