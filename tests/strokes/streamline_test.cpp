#include "strokes/streamline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "strokes/shape_strokes.h"
#include "synthetic_canvas.h"

namespace relievo {
namespace {

// Circles about the origin: the tangent at p, of either sign.
glm::vec2 circle_axis(glm::vec2 p, bool flip) {
  const float r = glm::length(p);
  if (r < 1e-6f) return glm::vec2(0.0f);
  const glm::vec2 t(-p.y / r, p.x / r);
  return flip ? -t : t;
}

const StepTest kAlways = [](glm::vec2, glm::vec2) { return true; };

TEST(Streamline, FollowsACircularFieldBothWays) {
  const AxisField field = [](glm::vec2 p) { return circle_axis(p, false); };
  const glm::vec2 seed(50.0f, 0.0f);
  const Streamline line = trace_streamline(seed, {0.0f, 1.0f}, 40.0f, field, kAlways);
  ASSERT_EQ(line.count, 9);
  EXPECT_EQ(line.seed_index, 4);
  EXPECT_NEAR(line.length, 40.0f, 1e-3f);
  for (int k = 0; k < line.count; ++k) EXPECT_NEAR(glm::length(line.points[size_t(k)]), 50.0f, 0.3f) << k;
  // Both ways from the seed: the ends lie on opposite sides of it.
  EXPECT_LT(line.points[0].y, -15.0f);
  EXPECT_GT(line.points[8].y, 15.0f);
  // Curved: the seed stands off the chord by the circle's sagitta (50 (1 − cos 0.4) ≈ 3.9 px).
  const glm::vec2 a = line.points[0], b = line.points[8];
  const float off = std::abs((b.x - a.x) * (seed.y - a.y) - (b.y - a.y) * (seed.x - a.x)) / glm::distance(a, b);
  EXPECT_NEAR(off, 50.0f * (1.0f - std::cos(0.4f)), 0.4f);
}

TEST(Streamline, SignFreeFieldGivesTheSameLine) {
  Rng rng(5);
  std::vector<uint8_t> flips(4096);
  for (uint8_t& f : flips) f = uint8_t(rng.below(2));
  // Each unit cell of the plane flips the sign at random.
  const AxisField noisy = [&](glm::vec2 p) {
    const size_t cell = size_t(int(std::floor(p.x)) & 63) * 64 + size_t(int(std::floor(p.y)) & 63);
    return circle_axis(p, flips[cell] != 0);
  };
  const AxisField clean = [](glm::vec2 p) { return circle_axis(p, false); };
  const Streamline a = trace_streamline({0.0f, 40.0f}, {1.0f, 0.0f}, 30.0f, noisy, kAlways);
  const Streamline b = trace_streamline({0.0f, 40.0f}, {1.0f, 0.0f}, 30.0f, clean, kAlways);
  ASSERT_EQ(a.count, b.count);
  for (int k = 0; k < a.count; ++k) EXPECT_NEAR(glm::distance(a.points[size_t(k)], b.points[size_t(k)]), 0.0f, 1e-4f);
}

TEST(Streamline, StopsAtABoundaryAndGivesTheStepsToTheOtherSide) {
  const AxisField field = [](glm::vec2) { return glm::vec2(1.0f, 0.0f); };
  const StepTest before_wall = [](glm::vec2, glm::vec2 b) { return b.x < 5.0f; };
  const Streamline line = trace_streamline({0.0f, 0.0f}, {1.0f, 0.0f}, 16.0f, field, before_wall);
  ASSERT_EQ(line.count, 9);
  EXPECT_NEAR(line.length, 16.0f, 1e-4f);
  for (int k = 0; k < line.count; ++k) EXPECT_LT(line.points[size_t(k)].x, 5.0f);
  EXPECT_NEAR(line.points[0].x, -12.0f, 1e-4f);  // two steps forward, six back
}

TEST(Streamline, StopsAtASharpTurn) {
  // Straight along x for x < 3, then straight up: a 90° corner.
  const AxisField field = [](glm::vec2 p) { return p.x < 3.0f ? glm::vec2(1.0f, 0.0f) : glm::vec2(0.0f, 1.0f); };
  const StepTest wall_behind = [](glm::vec2, glm::vec2 b) { return b.x > -1.5f; };
  const Streamline line = trace_streamline({0.0f, 0.0f}, {1.0f, 0.0f}, 16.0f, field, wall_behind);
  EXPECT_LT(line.count, 9);
  for (int k = 0; k < line.count; ++k) EXPECT_NEAR(line.points[size_t(k)].y, 0.0f, 1e-4f);
  EXPECT_NEAR(line.length, 2.0f * float(line.count - 1), 1e-4f);
}

TEST(Streamline, BendsNoFurtherThanMaxBendFromTheSeedsAxis) {
  // A tight circle (radius 10) and a long line: unbounded, it would wind round more than half the circle.
  const AxisField field = [](glm::vec2 p) { return circle_axis(p, false); };
  const glm::vec2 seed(10.0f, 0.0f), axis(0.0f, 1.0f);
  StreamlineParams params;
  const Streamline free = trace_streamline(seed, axis, 40.0f, field, kAlways, params);
  params.max_bend_degrees = 45.0f;
  const Streamline bent = trace_streamline(seed, axis, 40.0f, field, kAlways, params);
  EXPECT_EQ(free.count, 9);
  EXPECT_LT(bent.count, free.count);
  // Every step heads within 45° of the seed's axis (either way along it).
  for (int k = 0; k + 1 < bent.count; ++k) {
    const glm::vec2 step = glm::normalize(bent.points[size_t(k + 1)] - bent.points[size_t(k)]);
    EXPECT_GE(std::abs(glm::dot(step, axis)), std::cos(0.25f * std::numbers::pi_v<float>) - 1e-4f) << k;
  }
  params.max_bend_degrees = 0.0f;
  EXPECT_THROW(trace_streamline(seed, axis, 40.0f, field, kAlways, params), InputError);
}

TEST(Streamline, RejectsBadSteps) {
  const AxisField field = [](glm::vec2) { return glm::vec2(1.0f, 0.0f); };
  StreamlineParams p;
  p.steps = kStrokePathPoints;
  EXPECT_THROW(trace_streamline({0, 0}, {1, 0}, 4.0f, field, kAlways, p), InputError);
  p.steps = 1;
  EXPECT_THROW(trace_streamline({0, 0}, {1, 0}, 4.0f, field, kAlways, p), InputError);
}

TEST(ShapeStrokes, CurvedStrokesBendWithTheContoursOfADisc) {
  Canvas canvas = test::make_disc_canvas(160, 160, {{{80.0f, 80.0f}, 70.0f, 0}});
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) canvas.target(x, y) = glm::vec3(float(x + y) / 320.0f);  // a gradient everywhere
  std::vector<Seed> seeds;
  for (float r : {30.0f, 45.0f, 60.0f})
    for (int k = 0; k < 8; ++k) {
      const float a = float(k) * 0.785f;
      seeds.push_back({{80.0f + r * std::cos(a), 80.0f + r * std::sin(a)}, 4.0f, 0.0f});
    }
  ShapeParams params;
  params.size_min = params.size_max = 60.0f;
  params.length_max = 0.8f;
  params.gradient_full = 1e-6f;  // every stroke reaches length_max: 48 × 12 px
  const ShapeResult shaped = shape_strokes(canvas, seeds, params);
  size_t curved = 0;
  for (const Stroke& s : shaped.strokes) {
    ASSERT_GE(s.path_points, 2);
    const float r = glm::distance(s.position, glm::vec2(80.0f));
    for (int k = 0; k < s.path_points; ++k) {
      const glm::vec2 p = s.path[size_t(k)];
      EXPECT_NEAR(glm::distance(p, glm::vec2(80.0f)), r, 1.5f);  // on the contour line through the seed
      EXPECT_EQ(canvas.object_id(int(p.x), int(p.y)), 0);
    }
    const glm::vec2 a = s.path[0], b = s.path[size_t(s.path_points - 1)];
    const glm::vec2 mid = s.path[size_t(s.path_points / 2)];
    const float off = std::abs((b.x - a.x) * (mid.y - a.y) - (b.y - a.y) * (mid.x - a.x)) / glm::distance(a, b);
    curved += off > 1.0f;
    EXPECT_LE(s.length_px() - s.width_px(), 36.0f + 1e-3f);
  }
  EXPECT_GE(curved, shaped.strokes.size() * 3 / 4);
}

TEST(ShapeStrokes, StrokeColourIsTheMeanOverItsFootprint) {
  // A disc coloured by x only: a horizontal stroke averages over its length, a vertical one does not.
  Canvas canvas = test::make_disc_canvas(120, 120, {{{60.0f, 60.0f}, 58.0f, 0}});
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 120; ++x) canvas.target(x, y) = glm::vec3(float(x) / 120.0f, 0.5f, 0.5f);
  ShapeParams params;
  params.curved = false;
  params.direction_window = 0;
  params.size_min = params.size_max = 40.0f;
  params.gradient_full = 1e-6f;
  // On the vertical diameter the contour tangent is horizontal: the stroke's centre line (24 px) runs
  // over x from about 48 to 72 px.
  const std::vector<Seed> seeds = {{{60.5f, 20.5f}, 4.0f, 0.0f}};
  const Stroke s = shape_strokes(canvas, seeds, params).strokes[0];
  const float own = canvas.target(60, 20).r;
  EXPECT_NEAR(s.color.r, own, 0.03f);  // symmetric about the seed: the mean is the seed's colour …
  // … but it is a mean: every colour along the stroke took part (checked on an asymmetric colour).
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 120; ++x) canvas.target(x, y) = glm::vec3(x > 60 ? 1.0f : 0.0f, 0.5f, 0.5f);
  const Stroke half = shape_strokes(canvas, seeds, params).strokes[0];
  EXPECT_GT(half.color.r, 0.3f);
  EXPECT_LT(half.color.r, 0.7f);
}

}  // namespace
}  // namespace relievo
