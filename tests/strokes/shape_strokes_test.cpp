#include "strokes/shape_strokes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "helpers.h"
#include "seed_index.h"
#include "strokes/poisson_sampler.h"
#include "synthetic_canvas.h"

namespace relievo {
namespace {

std::vector<Seed> seeds_on(const Canvas& canvas, float r_min = 2.0f, float r_max = 8.0f, uint64_t seed = 1) {
  SamplerParams p;
  p.r_min = r_min;
  p.r_max = r_max;
  return sample_poisson(canvas.detail, test::coverage_mask(canvas), p, seed).seeds;
}

// A rasterized sphere (the real pipeline's canvas), 256 px.
Canvas sphere_canvas(int size = 256) {
  CanvasParams params;
  params.width = size;
  return render_canvas(test::make_sphere(1.0f, 48, 96), params).canvas;
}

glm::vec2 coverage_centroid(const Canvas& c) {
  glm::dvec2 sum(0.0);
  size_t n = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x)
      if (c.covered(x, y)) {
        sum += glm::dvec2(x + 0.5, y + 0.5);
        ++n;
      }
  return glm::vec2(sum / double(n));
}

// Fraction of strokes (at least `inset` px inside the silhouette) within `degrees` of the tangent of
// the circle through them around `centre`.
double fraction_concentric(const std::vector<Stroke>& strokes, const Canvas& c, glm::vec2 centre, float degrees,
                           float inset = 0.0f) {
  size_t n = 0, good = 0;
  for (const Stroke& s : strokes) {
    const glm::vec2 radial = s.position - centre;
    if (glm::length(radial) < 3.0f) continue;  // the centre has no tangent
    if (sample_bilinear(c.silhouette_distance, s.position) < inset) continue;
    ++n;
    good += axis_angle_degrees(s.direction, {-radial.y, radial.x}) <= degrees;
  }
  return n == 0 ? 0.0 : double(good) / double(n);
}

TEST(ShapeStrokes, ContourDirectionsAreConcentricOnASyntheticDisc) {
  const Canvas c = test::make_disc_canvas(200, 200, {{{100.0f, 100.0f}, 80.0f, 0}});
  const ShapeResult r = shape_strokes(c, seeds_on(c));
  ASSERT_GT(r.strokes.size(), 300u);
  EXPECT_GE(fraction_concentric(r.strokes, c, {100.0f, 100.0f}, 6.0f), 0.95);
}

TEST(ShapeStrokes, ContourDirectionsAreConcentricOnARasterizedSphere) {
  const Canvas c = sphere_canvas();
  const ShapeResult r = shape_strokes(c, seeds_on(c));
  ASSERT_GT(r.strokes.size(), 300u);
  const double fraction = fraction_concentric(r.strokes, c, coverage_centroid(c), 6.0f);
  RecordProperty("fraction_within_6_degrees", std::to_string(fraction));
  EXPECT_GE(fraction, 0.95);
}

TEST(ShapeStrokes, WeightsGrowTowardTheSilhouette) {
  const Canvas c = sphere_canvas();
  const ShapeResult r = shape_strokes(c, seeds_on(c));
  const glm::vec2 centre = coverage_centroid(c);
  float radius = 0.0f;
  for (const Stroke& s : r.strokes) radius = std::max(radius, glm::distance(s.position, centre));
  // Mean weight per ring of the disc, from the centre out: must increase ring by ring.
  constexpr int kRings = 6;
  double sum[kRings] = {}, count[kRings] = {};
  for (const Stroke& s : r.strokes) {
    const int ring = std::min(kRings - 1, int(float(kRings) * glm::distance(s.position, centre) / radius));
    sum[ring] += s.weight;
    count[ring] += 1.0;
  }
  for (int i = 1; i < kRings; ++i) {
    ASSERT_GT(count[i], 0.0);
    EXPECT_GT(sum[i] / count[i], sum[i - 1] / count[i - 1]) << "ring " << i;
  }
  // And exactly 1 / (ε + distance) on the analytic disc.
  const Canvas disc = test::make_disc_canvas(120, 120, {{{60.0f, 60.0f}, 50.0f, 0}});
  ShapeParams params;
  params.weight_epsilon = 2.0f;
  for (const Stroke& s : shape_strokes(disc, seeds_on(disc), params).strokes) {
    const float d = sample_bilinear(disc.silhouette_distance, s.position);
    EXPECT_NEAR(s.weight, 1.0f / (2.0f + d), 1e-5f);
  }
}

TEST(ShapeStrokes, NeighbouringDirectionsVarySmoothly) {
  const Canvas c = sphere_canvas();
  const ShapeResult r = shape_strokes(c, seeds_on(c));
  std::vector<glm::vec2> points;
  for (const Stroke& s : r.strokes) points.push_back(s.position);
  const test::PointIndex index(points, 8.0f, c.width, c.height);
  const glm::vec2 centre = coverage_centroid(c);
  std::vector<float> angles;
  for (size_t i = 0; i < r.strokes.size(); ++i) {
    if (glm::distance(points[i], centre) < 12.0f) continue;  // the tangent field's one singularity
    index.visit(points[i], 8.0f, [&](size_t j) {
      if (j != i && glm::distance(points[i], points[j]) < 8.0f)
        angles.push_back(axis_angle_degrees(r.strokes[i].direction, r.strokes[j].direction));
    });
  }
  ASSERT_GT(angles.size(), 1000u);
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() / 2], 3.0f);
  EXPECT_LT(angles[angles.size() * 95 / 100], 10.0f);
}

TEST(ShapeStrokes, DirectionsAreCanonicalUnitAxes) {
  const Canvas c = sphere_canvas(128);
  for (const Stroke& s : shape_strokes(c, seeds_on(c)).strokes) {
    EXPECT_NEAR(glm::length(s.direction), 1.0f, 1e-5f);
    EXPECT_TRUE(s.direction.x > 0.0f || (s.direction.x == 0.0f && s.direction.y > 0.0f));
  }
  EXPECT_EQ(canonical_axis({-1.0f, -1.0f}), canonical_axis({1.0f, 1.0f}));
  EXPECT_EQ(canonical_axis({0.0f, -2.0f}), glm::vec2(0.0f, 1.0f));
  EXPECT_NEAR(axis_angle_degrees({1.0f, 0.0f}, {-1.0f, 0.01f}), 0.573f, 0.01f);
}

TEST(ShapeStrokes, LengthWidthSizeColourObjectFollowTheCanvas) {
  const Canvas c = test::make_disc_canvas(240, 120, {{{60.0f, 60.0f}, 50.0f, 0}, {{180.0f, 60.0f}, 50.0f, 3}},
                                          [](float x, float) { return x / 240.0f; });
  ShapeParams params;
  params.size_min = 10.0f;
  params.size_max = 30.0f;
  params.length_max = 0.9f;
  params.curved = false;  // the rule's own lengths (a curved line may end early and shorten its stroke)
  const std::vector<Seed> seeds = seeds_on(c);
  const ShapeResult r = shape_strokes(c, seeds, params);
  ASSERT_EQ(r.strokes.size(), seeds.size());
  bool long_seen = false;
  for (size_t i = 0; i < seeds.size(); ++i) {
    const Stroke& s = r.strokes[i];
    const int x = int(seeds[i].position.x), y = int(seeds[i].position.y);
    EXPECT_EQ(s.position, seeds[i].position);
    EXPECT_GE(s.length, 0.5f);
    EXPECT_LE(s.length, 0.9f + 1e-6f);
    EXPECT_FLOAT_EQ(s.width, 1.0f - s.length);
    EXPECT_NEAR(s.size, 30.0f - 20.0f * seeds[i].detail, 1e-4f);
    EXPECT_LT(glm::distance(s.color, c.target(x, y)), 0.08f);  // the mean over its footprint
    EXPECT_EQ(s.object, c.object_id(x, y));
    EXPECT_EQ(s.detail, seeds[i].detail);
    long_seen = long_seen || s.length > 0.6f;
  }
  EXPECT_TRUE(long_seen);  // the shading's gradient does lengthen some strokes
  params.color = ColorSource::albedo;
  const ShapeResult a = shape_strokes(c, seeds, params);
  for (size_t i = 0; i < seeds.size(); ++i)
    EXPECT_LT(glm::distance(a.strokes[i].color, c.albedo(int(seeds[i].position.x), int(seeds[i].position.y))), 0.08f);
}

TEST(ShapeStrokes, GradientDirectionRunsAlongImageEdges) {
  // Shade varies with x only: the edges (isophotes) are vertical, so strokes are vertical.
  Canvas c = test::make_disc_canvas(160, 160, {{{80.0f, 80.0f}, 70.0f, 0}});
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) c.target(x, y) = glm::vec3(float(x) / 160.0f);
  ShapeParams params;
  params.direction = DirectionSource::gradient;
  const ShapeResult r = shape_strokes(c, seeds_on(c), params);
  size_t vertical = 0;
  for (const Stroke& s : r.strokes) vertical += axis_angle_degrees(s.direction, {0.0f, 1.0f}) < 2.0f;
  EXPECT_GE(double(vertical), 0.99 * double(r.strokes.size()));
  EXPECT_EQ(r.report.fallback_directions, 0u);
  // A flat image has no gradient: every stroke falls back to the contour.
  for (auto& p : c.target.pixels) p = glm::vec3(0.5f);
  const ShapeResult flat = shape_strokes(c, seeds_on(c), params);
  EXPECT_EQ(flat.report.fallback_directions, flat.strokes.size());
  EXPECT_GE(fraction_concentric(flat.strokes, c, {80.0f, 80.0f}, 6.0f), 0.95);
}

TEST(ShapeStrokes, CurvatureDirectionReadsThePrincipalDirectionLayer) {
  Canvas c = test::make_disc_canvas(100, 100, {{{50.0f, 50.0f}, 40.0f, 0}});
  ShapeParams params;
  params.direction = DirectionSource::curvature;
  EXPECT_THROW(shape_strokes(c, seeds_on(c), params), InputError);
  // Alternate the sign pixel by pixel: the axis must survive interpolation.
  c.principal_direction = Image<glm::vec2>(100, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) c.principal_direction(x, y) = ((x + y) % 2 ? 1.0f : -1.0f) * glm::vec2(0.6f, 0.8f);
  for (const Stroke& s : shape_strokes(c, seeds_on(c), params).strokes)
    EXPECT_LT(axis_angle_degrees(s.direction, {0.6f, 0.8f}), 0.1f);
}

TEST(ShapeStrokes, BlurAbstractsLowDetailColoursOnly) {
  // A fine checkerboard; detail 0 on the left half, 1 on the right.
  Canvas c = test::make_disc_canvas(200, 200, {{{100.0f, 100.0f}, 95.0f, 0}},
                                    [](float x, float) { return x < 100.0f ? 0.0f : 1.0f; });
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x)
      if (c.covered(x, y)) c.target(x, y) = glm::vec3(((x / 2 + y / 2) % 2) ? 1.0f : 0.0f);
  const std::vector<Seed> seeds = seeds_on(c);
  ShapeParams params;
  params.blur_radius = 8.0f;
  const ShapeResult sharp = shape_strokes(c, seeds, {});
  const ShapeResult blurred = shape_strokes(c, seeds, params);
  double spread_sharp = 0.0, spread_blurred = 0.0;
  size_t left = 0;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (seeds[i].position.x >= 90.0f) {
      if (seeds[i].position.x > 100.0f) {
        EXPECT_EQ(blurred.strokes[i].color, sharp.strokes[i].color);
      }
      continue;
    }
    ++left;
    spread_sharp += std::abs(sharp.strokes[i].color.r - 0.5f);
    spread_blurred += std::abs(blurred.strokes[i].color.r - 0.5f);
  }
  ASSERT_GT(left, 20u);
  EXPECT_LT(spread_blurred, 0.2 * spread_sharp);
}

TEST(ShapeStrokes, RejectsMissingLayersAndBadParams) {
  const Canvas c = test::make_disc_canvas(50, 50, {{{25.0f, 25.0f}, 20.0f, 0}});
  Canvas broken = c;
  broken.tangent = Image<glm::vec2>();
  EXPECT_THROW(shape_strokes(broken, {}), InputError);
  ShapeParams p;
  p.length_max = 1.2f;
  EXPECT_THROW(shape_strokes(c, {}, p), InputError);
  p = {};
  p.size_max = 1.0f;
  EXPECT_THROW(shape_strokes(c, {}, p), InputError);
}

}  // namespace
}  // namespace relievo
