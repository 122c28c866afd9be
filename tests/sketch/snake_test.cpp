// The snake (refine_contour): it settles on a disk's edge from a circle 10 px off, inside or out, and on
// a flat image keeps its place (with the rest shape) or shrinks (with KWT's original energy).
#include "sketch/snake.h"

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "core/error.h"
#include "relief/polygon.h"

namespace relievo {
namespace {

constexpr glm::vec2 kCentre(80.0f, 76.0f);
constexpr float kRadius = 40.0f;

// A bright disk on a dark ground, its edge anti-aliased by 4×4 supersampling.
Image<float> disk_image() {
  Image<float> image(160, 150, 0.1f);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      int inside = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          inside += glm::distance(glm::vec2(x + (i + 0.5f) / 4, y + (j + 0.5f) / 4), kCentre) < kRadius;
      image(x, y) += 0.8f * float(inside) / 16.0f;
    }
  return image;
}

std::vector<glm::vec2> circle(glm::vec2 centre, float radius, int n, float wobble = 0.0f) {
  std::vector<glm::vec2> points;
  for (int i = 0; i < n; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(n);
    const float r = radius + wobble * std::sin(3.0f * a);
    points.push_back(centre + r * glm::vec2(std::cos(a), std::sin(a)));
  }
  return points;
}

double mean_edge_distance(const std::vector<glm::vec2>& contour) {
  double sum = 0.0;
  for (const glm::vec2 p : contour) sum += std::abs(glm::distance(p, kCentre) - kRadius);
  return sum / double(contour.size());
}

TEST(Snake, SettlesOnADiskEdgeFromOutsideAndInside) {
  const Image<float> image = disk_image();
  for (const float start : {kRadius + 10.0f, kRadius - 10.0f}) {
    // Off-centre and lumpy too, so the snake must move points by different amounts.
    const std::vector<glm::vec2> initial = circle(kCentre + glm::vec2(2.0f, -1.5f), start, 40, 2.0f);
    ASSERT_GT(mean_edge_distance(initial), 8.0);
    const std::vector<glm::vec2> settled = refine_contour(image, initial);
    EXPECT_LT(mean_edge_distance(settled), 1.5) << "from radius " << start;
    std::cout << "from radius " << start << ": mean distance to the edge " << mean_edge_distance(initial)
              << " -> " << mean_edge_distance(settled) << " px\n";
    double worst = 0.0;
    for (const glm::vec2 p : settled)
      worst = std::max(worst, double(std::abs(glm::distance(p, kCentre) - kRadius)));
    EXPECT_LT(worst, 3.0) << "from radius " << start;
    // Still evenly spaced: the stages re-space the points the image force bunches.
    float shortest = INFINITY, longest = 0.0f;
    for (size_t i = 0; i < settled.size(); ++i) {
      const float step = glm::distance(settled[i], settled[(i + 1) % settled.size()]);
      shortest = std::min(shortest, step);
      longest = std::max(longest, step);
    }
    EXPECT_LT(longest, 1.5f * shortest) << "from radius " << start;
  }
}

TEST(Snake, KeepsItsPlaceOnAFlatImage) {
  const Image<float> flat(120, 100, 0.5f);
  const std::vector<glm::vec2> initial = circle({60, 50}, 30, 50, 3.0f);
  const SnakeParams params;
  const std::vector<glm::vec2> resampled =
      resample_closed(initial, params.spacing, params.min_points, params.max_points);
  const std::vector<glm::vec2> settled = refine_contour(flat, initial, params);
  ASSERT_EQ(settled.size(), resampled.size());
  double worst = 0.0;
  for (size_t i = 0; i < settled.size(); ++i)
    worst = std::max(worst, double(glm::distance(settled[i], resampled[i])));
  EXPECT_LT(worst, 0.05);

  // So do the smallest contours, whose pentadiagonal bands wrap onto each other.
  for (const int n : {4, 5, 6}) {
    SnakeParams few = params;
    few.min_points = few.max_points = n;
    const std::vector<glm::vec2> start = resample_closed(initial, 0.0f, n, n);
    const std::vector<glm::vec2> kept = refine_contour(flat, initial, few);
    ASSERT_EQ(kept.size(), size_t(n));
    for (int i = 0; i < n; ++i) EXPECT_LT(glm::distance(kept[size_t(i)], start[size_t(i)]), 0.05f) << n;
  }

  // KWT's original internal energy has no rest shape: its elasticity shrinks the closed contour.
  SnakeParams original = params;
  original.rest_shape = false;
  const std::vector<glm::vec2> shrunk = refine_contour(flat, initial, original);
  EXPECT_LT(std::abs(signed_area2(shrunk)), 0.9 * std::abs(signed_area2(initial)));
}

TEST(Snake, MaxDisplacementBoundsEveryPoint) {
  const Image<float> image = disk_image();
  SnakeParams params;
  params.max_displacement = 4.0f;
  const std::vector<glm::vec2> initial = circle(kCentre, kRadius + 10.0f, 64);
  const std::vector<glm::vec2> settled = refine_contour(image, initial, params);
  for (const glm::vec2 p : settled) {
    const float r = glm::distance(p, kCentre);
    EXPECT_GE(r, kRadius + 10.0f - 4.0f - 0.5f);  // 0.5: the chords of the resampled 64-gon
    EXPECT_LT(r, kRadius + 10.0f);
  }
}

TEST(Snake, RefusesBadInput) {
  const Image<float> image(10, 10, 0.5f);
  const std::vector<glm::vec2> ok = circle({5, 5}, 3, 8);
  EXPECT_THROW(refine_contour(Image<float>(), ok), InputError);
  EXPECT_THROW(refine_contour(image, {{1, 1}, {2, 2}}), InputError);
  EXPECT_THROW(refine_contour(image, {{1, 1}, {1, 1}, {1, 1}}), InputError);
  EXPECT_THROW(refine_contour(image, {{1, 1}, {NAN, 2}, {3, 1}}), InputError);
  SnakeParams bad;
  bad.gamma = 0.0f;
  EXPECT_THROW(refine_contour(image, ok, bad), InputError);
  bad = {};
  bad.sigmas = {2.0f, -1.0f};
  EXPECT_THROW(refine_contour(image, ok, bad), InputError);
}

}  // namespace
}  // namespace relievo
