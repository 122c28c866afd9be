#include "relief/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

#include "relief/outline_shapes.h"

namespace relievo {

TEST(Polygon, AreaPerimeterAndContainment) {
  const Polygon square = test::rectangle_polygon({0, 0}, 2.0f, 1.0f, 0.25f);
  EXPECT_NEAR(signed_area2(square.loop(0)), 4.0, 1e-6);
  EXPECT_NEAR(perimeter(square.loop(0)), 6.0, 1e-6);
  EXPECT_TRUE(contains(square.loop(0), {1.0f, 0.5f}));
  EXPECT_FALSE(contains(square.loop(0), {2.5f, 0.5f}));
  EXPECT_EQ(square.next(square.loop_starts[1] - 1), 0u);
}

TEST(Polygon, DouglasPeuckerStaysWithinTolerance) {
  relievo::Rng rng(3, 0);
  std::vector<glm::vec2> loop = test::noisy_star(rng, {0, 0}, 1.0f, 2.0f, 5, 400, 0.01f).points;
  const float tol = 0.02f;
  const std::vector<glm::vec2> simple = simplify_closed(loop, tol);
  EXPECT_LT(simple.size(), loop.size());
  EXPECT_GE(simple.size(), 10u);
  // Every original point lies within tol of the simplified loop.
  for (const glm::vec2& p : loop) {
    float best = 1e9f;
    for (size_t i = 0; i < simple.size(); ++i) {
      const glm::vec2 a = simple[i], b = simple[(i + 1) % simple.size()];
      const float t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
      best = std::min(best, glm::distance(p, a + t * (b - a)));
    }
    EXPECT_LE(best, tol * 1.001f);
  }
}

TEST(Polygon, ResamplingGivesEvenEdges) {
  const Polygon disc = test::disc_polygon({0, 0}, 1.0f, 17);
  const std::vector<glm::vec2> even = resample_closed(disc.loop(0), 0.1f, 8, 2000);
  EXPECT_NEAR(double(even.size()), perimeter(disc.loop(0)) / 0.1, 1.0);
  double lo = 1e9, hi = 0;
  for (size_t i = 0; i < even.size(); ++i) {
    const double d = glm::distance(even[i], even[(i + 1) % even.size()]);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  // Chords of equal arc length: equal up to the corner cuts of the 17-gon.
  EXPECT_GT(lo / hi, 0.85);
  EXPECT_EQ(resample_closed(disc.loop(0), 10.0f, 8, 2000).size(), 8u);  // min_points
  EXPECT_EQ(resample_closed(disc.loop(0), 1e-4f, 8, 50).size(), 50u);   // max_points
}

TEST(Polygon, SimplicityCheckCatchesCrossingsTouchesAndBadHoles) {
  EXPECT_TRUE(is_simple(test::disc_polygon({0, 0}, 1.0f, 32), 1e-3f));
  EXPECT_TRUE(is_simple(test::rectangle_polygon({0, 0}, 3.0f, 1.0f, 0.1f), 1e-3f));  // collinear runs
  Polygon bow_tie;
  bow_tie.add_loop(std::vector<glm::vec2>{{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_FALSE(is_simple(bow_tie, 1e-3f));
  Polygon touching;  // a vertex within 1e-4 of a non-adjacent edge
  touching.add_loop(std::vector<glm::vec2>{{0, 0}, {2, 0}, {2, 2}, {1, 0.0001f}, {0, 2}});
  EXPECT_TRUE(is_simple(touching, 1e-5f));
  EXPECT_FALSE(is_simple(touching, 1e-3f));
  Polygon spike;  // folds straight back on itself
  spike.add_loop(std::vector<glm::vec2>{{0, 0}, {2, 0}, {1, 0}, {1, 1}});
  EXPECT_FALSE(is_simple(spike, 1e-3f));
  Polygon hole_crossing = test::disc_polygon({0, 0}, 1.0f, 32);
  std::vector<glm::vec2> hole = test::radial_loop({0.8f, 0}, 16, [](float) { return 0.5f; });
  std::reverse(hole.begin(), hole.end());
  hole_crossing.add_loop(hole);
  EXPECT_FALSE(is_simple(hole_crossing, 1e-3f));
  EXPECT_TRUE(is_simple(test::annulus_polygon({0, 0}, 0.5f, 1.0f, 16, 32), 1e-3f));
  Polygon nan_point = test::disc_polygon({0, 0}, 1.0f, 8);
  nan_point.points[3].x = std::nanf("");
  EXPECT_FALSE(is_simple(nan_point, 1e-3f));
}

}  // namespace relievo
