#include "strokes/planar_render.h"

#include <gtest/gtest.h>

#include <vector>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "helpers.h"
#include "strokes/make_strokes.h"
#include "synthetic_canvas.h"

namespace relievo {
namespace {

const Canvas& sphere_canvas() {
  static const Canvas canvas = [] {
    CanvasParams params;
    params.width = 320;
    return render_canvas(test::make_sphere(1.0f, 48, 96, true), params).canvas;
  }();
  return canvas;
}

TEST(RenderPlanar, DefaultParametersCoverTheModel) {
  // A real rasterized sphere (half red: dense and sparse strokes) and two synthetic discs with a detail ramp.
  const Canvas discs = test::make_disc_canvas(400, 220, {{{100.0f, 110.0f}, 90.0f, 0}, {{300.0f, 110.0f}, 90.0f, 1}},
                                              [](float x, float) { return x / 400.0f; });
  for (const Canvas* canvas : {&sphere_canvas(), &discs}) {
    const StrokeSet set = make_strokes(*canvas);
    const PlanarRender render = render_planar(set.strokes, canvas->width, canvas->height);
    const double fraction = painted_fraction(render, test::coverage_mask(*canvas));
    RecordProperty("painted_fraction", std::to_string(fraction));
    EXPECT_GE(fraction, 0.99);
    EXPECT_EQ(render.report.strokes_drawn, set.strokes.size());
  }
}

TEST(RenderPlanar, SameStrokesSameImage) {
  const StrokeSet set = make_strokes(sphere_canvas());
  const PlanarRender a = render_planar(set.strokes, 320, 320), b = render_planar(set.strokes, 320, 320);
  EXPECT_EQ(a.color.pixels, b.color.pixels);
  EXPECT_EQ(a.alpha.pixels, b.alpha.pixels);
  // The seed picks the bristle textures.
  const PlanarRender c = render_planar(set.strokes, 320, 320, {}, 99);
  EXPECT_NE(a.color.pixels, c.color.pixels);
}

TEST(RenderPlanar, InnerStrokesArePaintedOverOuterOnes) {
  // Two crossing strokes: the heavier (outer) one is painted first, so the lighter one shows on top.
  Stroke outer, inner;
  outer.position = inner.position = {32.0f, 32.0f};
  outer.direction = {1.0f, 0.0f};
  inner.direction = {0.0f, 1.0f};
  outer.length = inner.length = 0.6f;
  outer.width = inner.width = 0.4f;
  outer.size = inner.size = 40.0f;
  outer.color = {1.0f, 0.0f, 0.0f};
  inner.color = {0.0f, 0.0f, 1.0f};
  outer.weight = 2.0f;
  inner.weight = 0.5f;
  PlanarParams params;
  params.jitter = 0.0f;
  for (const auto& strokes : {std::vector<Stroke>{outer, inner}, std::vector<Stroke>{inner, outer}}) {
    const PlanarRender r = render_planar(strokes, 64, 64, params);
    const glm::vec3 centre = r.color(32, 32);
    EXPECT_GT(centre.b, 0.7f);
    EXPECT_LT(centre.r, 0.3f);
    // Far from both, the bare canvas.
    EXPECT_EQ(r.color(2, 2), params.background);
    EXPECT_EQ(r.alpha(2, 2), 0.0f);
  }
}

TEST(RenderPlanar, FootprintFollowsLengthWidthAndDirection) {
  Stroke s;
  s.position = {50.0f, 50.0f};
  s.direction = glm::normalize(glm::vec2(1.0f, 1.0f));
  s.length = 0.8f;
  s.width = 0.2f;
  s.size = 60.0f;  // 48 × 12 px, diagonal
  s.color = glm::vec3(0.2f);
  const PlanarRender r = render_planar({s}, 100, 100);
  const auto painted = [&](float along, float across) {
    const glm::vec2 u = s.direction, v(-u.y, u.x);
    const glm::vec2 p = s.position + along * u + across * v;
    return r.alpha(int(p.x), int(p.y)) >= 0.5f;
  };
  EXPECT_TRUE(painted(0.0f, 0.0f));
  EXPECT_TRUE(painted(15.0f, 0.0f));
  EXPECT_TRUE(painted(-15.0f, 0.0f));
  EXPECT_TRUE(painted(0.0f, 3.0f));
  EXPECT_FALSE(painted(0.0f, 9.0f));
  EXPECT_FALSE(painted(27.0f, 0.0f));
  for (float a : r.alpha.pixels) {
    EXPECT_GE(a, 0.0f);
    EXPECT_LE(a, 1.0f);
  }
}

TEST(RenderPlanar, RejectsBadInput) {
  EXPECT_THROW(render_planar({}, -1, 4), InputError);
  PlanarParams p;
  p.opacity = 0.0f;
  EXPECT_THROW(render_planar({}, 4, 4, p), InputError);
  const PlanarRender empty = render_planar({}, 4, 4);
  EXPECT_THROW(painted_fraction(empty, Image<uint8_t>(3, 4, 1)), InputError);
  EXPECT_EQ(painted_fraction(empty, Image<uint8_t>(4, 4, 0)), 1.0);
  EXPECT_EQ(painted_fraction(empty, Image<uint8_t>(4, 4, 1)), 0.0);
}

}  // namespace
}  // namespace relievo
