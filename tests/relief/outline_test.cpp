#include "relief/outline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "relief/outline_shapes.h"

namespace relievo {

namespace {

Stroke stroke_at(glm::vec2 p, glm::vec2 dir, float size, float length) {
  Stroke s;
  s.position = p;
  s.direction = glm::normalize(dir);
  s.size = size;
  s.length = length;
  s.width = 1.0f - length;
  s.color = glm::vec3(0.2f, 0.4f, 0.6f);
  return s;
}

double area_px(const Polygon& p, int canvas_width) {
  double a = 0.0;
  for (size_t l = 0; l < p.loop_count(); ++l) a += 0.5 * signed_area2(p.loop(l));
  return a * double(canvas_width) * double(canvas_width);
}

}  // namespace

TEST(Outline, OneCapsuleStrokeOutlinesItsFootprint) {
  const std::vector<Stroke> strokes{stroke_at({100, 80}, {1, 1}, 40.0f, 0.75f)};  // 30 × 10 px
  OutlineParams params;
  params.closing_radius_px = 0.0f;
  const Outline o = outline_group(strokes, test::group_of(0, 1), 256, 200, params);
  ASSERT_TRUE(o.skip_reason.empty()) << o.skip_reason;
  ASSERT_EQ(o.polygons.size(), 1u);
  const Polygon& p = o.polygons[0];
  EXPECT_EQ(p.loop_count(), 1u);
  EXPECT_TRUE(is_simple(p, 1e-6f));
  EXPECT_GT(signed_area2(p.loop(0)), 0.0);  // counter-clockwise in relief space
  const double capsule = 20.0 * 10.0 + 3.14159265 * 25.0;
  EXPECT_NEAR(area_px(p, 256), capsule, 0.05 * capsule);  // chords of the resampling cut the caps
  // Every point lies on the capsule's outline (within the simplification tolerance and a resampling cut).
  const Footprint f = o.footprints[0];
  for (const glm::vec2& q : p.points) {
    const glm::vec2 px = relief_to_pixel(q, 256, 200);
    EXPECT_NEAR(footprint_distance(f, px, FootprintShape::capsule), 0.0f, 0.3f);
  }
  // Even edges.
  const float edge = mean_edge_length(p) * 256.0f;
  EXPECT_NEAR(edge, o.report.edge_length_px, 0.15f * o.report.edge_length_px);
}

TEST(Outline, EllipseFootprintsOutlineTheirEllipse) {
  const std::vector<Stroke> strokes{stroke_at({120, 90}, {3, -1}, 48.0f, 0.7f)};  // 33.6 × 14.4 px
  OutlineParams params;
  params.shape = FootprintShape::ellipse;
  params.closing_radius_px = 0.0f;
  const Outline o = outline_group(strokes, test::group_of(0, 1), 256, 200, params);
  ASSERT_EQ(o.polygons.size(), 1u) << o.skip_reason;
  const double ellipse = 3.14159265 * 16.8 * 7.2;
  EXPECT_NEAR(area_px(o.polygons[0], 256), ellipse, 0.05 * ellipse);
  for (const glm::vec2& q : o.polygons[0].points)
    EXPECT_NEAR(footprint_distance(o.footprints[0], relief_to_pixel(q, 256, 200), FootprintShape::ellipse),
                0.0f, 0.3f);
}

TEST(Outline, ClosingBridgesSmallGapsOnly) {
  // Two strokes end to end with a 2 px gap: joined by a 2 px closing, apart without it.
  const std::vector<Stroke> strokes{stroke_at({50, 50}, {1, 0}, 40.0f, 0.75f),
                                    stroke_at({82, 50}, {1, 0}, 40.0f, 0.75f)};
  OutlineParams open;
  open.closing_radius_px = 0.0f;
  EXPECT_EQ(outline_group(strokes, test::group_of(0, 2), 200, 100, open).polygons.size(), 2u);
  OutlineParams closed;
  closed.closing_radius_px = 2.0f;
  const Outline joined = outline_group(strokes, test::group_of(0, 2), 200, 100, closed);
  ASSERT_EQ(joined.polygons.size(), 1u);
  // The closing adds only the bridge, not a rim: the area grows by a few px² at most beyond the gap.
  EXPECT_LT(area_px(joined.polygons[0], 200), 2.0 * (200.0 + 3.14159265 * 25.0) + 40.0);
}

TEST(Outline, RingOfStrokesHasAHole) {
  std::vector<glm::vec2> path;
  for (int i = 0; i <= 24; ++i) {
    const float a = 2.0f * test::kPi * float(i) / 24.0f;
    path.push_back(glm::vec2(100, 100) + 40.0f * glm::vec2(std::cos(a), std::sin(a)));
  }
  const std::vector<Stroke> strokes = test::strokes_along(path, 30.0f, 0.7f, {glm::vec3(1, 0, 0)});
  const Outline o = outline_group(strokes, test::group_of(0, uint32_t(strokes.size())), 200, 200);
  ASSERT_EQ(o.polygons.size(), 1u);
  const Polygon& p = o.polygons[0];
  ASSERT_EQ(p.loop_count(), 2u);
  EXPECT_GT(signed_area2(p.loop(0)), 0.0);
  EXPECT_LT(signed_area2(p.loop(1)), 0.0);
  EXPECT_TRUE(contains(p.loop(1), pixel_to_relief({100, 100}, 200, 200)));
  EXPECT_TRUE(is_simple(p, 1e-6f));
}

TEST(Outline, DegenerateGroupsAreSkippedWithAReason) {
  const std::vector<Stroke> strokes{stroke_at({10, 10}, {1, 0}, 20.0f, 0.7f)};
  Group bad;
  bad.strokes = {0, 5};
  EXPECT_EQ(outline_group(strokes, bad, 64, 64).skip_reason, kSkipBadStrokeIndex);
  EXPECT_EQ(outline_group(strokes, Group{}, 64, 64).skip_reason, kSkipEmptyGroup);
  std::vector<Stroke> nan_strokes = strokes;
  nan_strokes[0].position.x = std::nanf("");
  const Outline nan_outline = outline_group(nan_strokes, test::group_of(0, 1), 64, 64);
  EXPECT_EQ(nan_outline.skip_reason, kSkipEmptyGroup);
  EXPECT_EQ(nan_outline.report.invalid_strokes, 1u);
  const std::vector<Stroke> tiny{stroke_at({10, 10}, {1, 0}, 1.0f, 0.5f)};  // 1 × 1 px (widened)
  EXPECT_EQ(outline_group(tiny, test::group_of(0, 1), 64, 64).skip_reason, kSkipTooSmall);
  EXPECT_THROW(outline_group(strokes, test::group_of(0, 1), 0, 64), InputError);
}

TEST(Outline, CollinearZeroWidthStrokesStillOutline) {
  // length 1 → width 0: the footprint is widened to min_width_px; collinear strokes give one thin piece.
  std::vector<glm::vec2> path;
  for (int i = 0; i < 6; ++i) path.push_back({20.0f + 8.0f * float(i), 30.0f});
  const std::vector<Stroke> strokes = test::strokes_along(path, 12.0f, 1.0f, {glm::vec3(0.5f)});
  OutlineParams params;
  params.min_width_px = 2.0f;
  const Outline o = outline_group(strokes, test::group_of(0, 6), 100, 60, params);
  ASSERT_EQ(o.polygons.size(), 1u) << o.skip_reason;
  EXPECT_TRUE(is_simple(o.polygons[0], 1e-6f));
}

TEST(Outline, LongLoopsRespectThePointBudget) {
  std::vector<glm::vec2> path;
  for (int i = 0; i < 200; ++i)
    path.push_back({10.0f + 4.0f * float(i), 50.0f + 20.0f * std::sin(0.05f * float(i))});
  const std::vector<Stroke> strokes = test::strokes_along(path, 20.0f, 0.7f, {glm::vec3(0.5f)});
  OutlineParams params;
  params.max_polygon_points = 300;
  const Outline o = outline_group(strokes, test::group_of(0, 200), 1000, 100, params);
  ASSERT_EQ(o.polygons.size(), 1u) << o.skip_reason;
  EXPECT_LE(o.polygons[0].points.size(), 301u);
}

}  // namespace relievo
