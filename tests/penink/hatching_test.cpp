// Controlled-density hatching (Winkenbach & Salesin 1996, §3.1): the apparent tone of a sphere hatched
// for a flat target tone stays at the target, where constant-width iso-lines do not (Fig. 2); filler
// strokes are drawn exactly where the spread gaps exceed d̄′; indication removes the texture where the
// red channel is 0 and keeps the outlines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/png.h"
#include "penink/domain.h"
#include "penink/penink.h"
#include "penink_helpers.h"

namespace relievo {
namespace {

struct Coverage {
  double mean = 0.0, deviation = 0.0;
  size_t windows = 0;
};

// Ink coverage of 16-pixel windows over the sphere's inner part (every pixel facing the eye within 55°).
Coverage window_coverage(const Image<float>& picture, const Canvas& canvas) {
  std::vector<double> values;
  for (int y0 = 0; y0 + 16 <= canvas.height; y0 += 16)
    for (int x0 = 0; x0 + 16 <= canvas.width; x0 += 16) {
      double ink = 0.0;
      bool inner = true;
      for (int y = y0; y < y0 + 16 && inner; ++y)
        for (int x = x0; x < x0 + 16; ++x) {
          if (!canvas.covered(x, y) || canvas.normal(x, y).z < 0.57f) inner = false;
          ink += 1.0 - picture(x, y);
        }
      if (inner) values.push_back(ink / 256.0);
    }
  Coverage c;
  c.windows = values.size();
  for (double v : values) c.mean += v / double(values.size());
  for (double v : values) c.deviation += (v - c.mean) * (v - c.mean) / double(values.size());
  c.deviation = std::sqrt(c.deviation);
  return c;
}

PeninkParams flat_tone(float tone) {
  PeninkParams params;
  params.tone.constant = tone;
  return params;
}

TEST(PeninkHatching, ControlledDensityKeepsTheApparentToneOfASphere) {
  const Mesh sphere = test::make_uv_sphere();
  const CanvasResult canvas = test::penink_canvas(sphere, 512);
  const SurfaceDomain domain = penink_domain(sphere, nullptr);
  const PeninkResult art = render_penink(sphere, canvas, domain, flat_tone(0.4f), {}, 7);
  const Image<float> picture = rasterize_drawing(art.drawing);
  write_png(test::output_dir("penink_hatching_controlled") / "controlled.png", grey8(picture));
  const Coverage c = window_coverage(picture, canvas.canvas);
  RecordProperty("coverage", std::to_string(c.mean) + " ± " + std::to_string(c.deviation));
  ASSERT_GT(c.windows, 100u);
  EXPECT_NEAR(c.mean, 0.40, 0.05);
  EXPECT_LE(c.deviation, 0.05);
  EXPECT_GT(art.report.layers.at("filler").strokes, 0u);
}

TEST(PeninkHatching, ConstantWidthIsoLinesDoNotKeepIt) {
  const Mesh sphere = test::make_uv_sphere();
  const CanvasResult canvas = test::penink_canvas(sphere, 512);
  const SurfaceDomain domain = penink_domain(sphere, nullptr);
  PeninkParams params = flat_tone(0.4f);
  params.layout.constant = true;
  params.layout.spreading = 1.0f;  // level-0 lines of constant thickness θ̄ = T̄·d̄′
  const PeninkResult art = render_penink(sphere, canvas, domain, params, {}, 7);
  const Image<float> picture = rasterize_drawing(art.drawing);
  write_png(test::output_dir("penink_hatching_constant") / "constant.png", grey8(picture));
  const Coverage c = window_coverage(picture, canvas.canvas);
  RecordProperty("coverage", std::to_string(c.mean) + " ± " + std::to_string(c.deviation));
  ASSERT_GT(c.windows, 100u);
  EXPECT_TRUE(std::abs(c.mean - 0.40) > 0.05 || c.deviation > 0.05) << c.mean << " ± " << c.deviation;
}

TEST(PeninkHatching, ThicknessFollowsThePapersFormulas) {
  // Level 0 at σ = 1 is θ = T/T̄ · ρ/ρ̄ · θ̄.
  EXPECT_FLOAT_EQ(hatch_thickness(0, 0.3f, 0.6f, 0.5f, 1.0f, 2.0f), 0.5f);
  // With σ = 4 and a uniform tone, levels 0 and 1 saturate, level 2 is full, level 3 stays empty.
  EXPECT_FLOAT_EQ(hatch_thickness(1, 0.4f, 0.4f, 1.0f, 4.0f, 2.0f), 2.0f);
  EXPECT_FLOAT_EQ(hatch_thickness(2, 0.4f, 0.4f, 1.0f, 4.0f, 2.0f), 2.0f);
  EXPECT_FLOAT_EQ(hatch_thickness(3, 0.4f, 0.4f, 1.0f, 4.0f, 2.0f), 0.0f);
  EXPECT_EQ(max_filler_level(4.0f), 2);
  EXPECT_EQ(max_filler_level(1.0f), 0);
}

// Distance from p to the nearest of `points` (a grid of 8-pixel cells).
struct NearestPoints {
  int cells_x = 0, cells_y = 0;
  std::vector<std::vector<glm::vec2>> cells;
  NearestPoints(int width, int height) : cells_x(width / 8 + 1), cells_y(height / 8 + 1), cells(size_t(cells_x * cells_y)) {}
  void add(glm::vec2 p) {
    const int cx = std::clamp(int(p.x / 8), 0, cells_x - 1), cy = std::clamp(int(p.y / 8), 0, cells_y - 1);
    cells[size_t(cy * cells_x + cx)].push_back(p);
  }
  float distance(glm::vec2 p) const {
    float best = 1e9f;
    const int cx = int(p.x / 8), cy = int(p.y / 8);
    for (int y = std::max(0, cy - 3); y <= std::min(cells_y - 1, cy + 3); ++y)
      for (int x = std::max(0, cx - 3); x <= std::min(cells_x - 1, cx + 3); ++x)
        for (glm::vec2 q : cells[size_t(y * cells_x + x)]) best = std::min(best, glm::length(q - p));
    return best;
  }
};

// With a flat tone T = T̄ the maximum spacing θ̄/T is d̄′ everywhere; with the lit tone it varies, which
// puts fillers both where they are needed and where they are not.
TEST(PeninkHatching, FillersAppearExactlyWhereTheSpreadGapsExceedTheMaximumSpacing) {
  const Mesh sphere = test::make_uv_sphere();
  const CanvasResult canvas = test::penink_canvas(sphere, 512);
  const Canvas& c = canvas.canvas;
  const SurfaceDomain domain = penink_domain(sphere, nullptr);
  PeninkParams params;
  params.layout.spreading = 8.0f;
  const PeninkResult art = render_penink(sphere, canvas, domain, params, {}, 3);
  const Image<float> tone = target_tone(c, canvas.camera, params.tone);
  ASSERT_NEAR(art.report.spacing.at(0), params.thickness_max / art.report.tone_max.at(0), 1e-4f);  // d̄′
  size_t drawn = 0, empty = 0;
  for (int level = 1; level <= max_filler_level(params.layout.spreading); ++level) {
    // The image-space gap a filler of this level closes: twice its distance to the lines below it.
    NearestPoints below(c.width, c.height);
    for (const TracedStroke& s : art.traced)
      if (s.line.level < level)
        for (size_t i = 0; i + 1 < s.samples.size(); ++i)
          for (float t = 0.0f; t < 1.0f; t += 0.25f) below.add(glm::mix(s.samples[i].pixel, s.samples[i + 1].pixel, t));
    for (const TracedStroke& s : art.traced) {
      if (s.line.level != level) continue;
      for (const InkSample& v : s.samples) {
        const int x = int(v.pixel.x), y = int(v.pixel.y);
        if (!c.covered(x, y) || c.normal(x, y).z < 0.57f) continue;
        const float gap = 2.0f * below.distance(v.pixel);
        const float spacing = params.thickness_max / tone(x, y);  // d̄′ · T̄ / T
        if (gap > 1.1f * spacing) {
          EXPECT_GT(v.thickness, 0.0f) << "level " << level << " gap " << gap << " at " << x << "," << y;
          ++drawn;
        } else if (gap < 0.9f * spacing) {
          EXPECT_EQ(v.thickness, 0.0f) << "level " << level << " gap " << gap << " at " << x << "," << y;
          ++empty;
        }
      }
    }
  }
  EXPECT_GT(drawn, 100u);
  EXPECT_GT(empty, 100u);
}

TEST(PeninkHatching, IndicationRemovesTextureWhereRedIsZeroAndKeepsOutlines) {
  Mesh sphere = test::make_uv_sphere();
  for (size_t i = 0; i < sphere.positions.size(); ++i)
    sphere.colors[i] = sphere.positions[i].x > 0.0f ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 0, 1);
  const CanvasResult canvas = test::penink_canvas(sphere, 256);
  const Canvas& c = canvas.canvas;
  const SurfaceDomain domain = penink_domain(sphere, nullptr);
  PeninkParams params = flat_tone(0.5f);
  params.indication = true;
  PeninkPlugins plugins;
  plugins.outlines.resize(1);
  plugins.outlines[0].push_back({{{20.0f, 128.0f}, {100.0f, 128.0f}}, {2.0f, 2.0f}});
  const PeninkResult art = render_penink(sphere, canvas, domain, params, plugins, 5);
  size_t on_red = 0, on_black = 0;
  for (const DrawingGroup& group : art.drawing.groups) {
    if (group.id.find("outline") != std::string::npos) {
      EXPECT_EQ(group.polygons.size(), 1u);
      continue;
    }
    for (const InkPolygon& polygon : group.polygons)
      for (glm::vec2 p : polygon.points) {
        const int x = std::clamp(int(p.x), 0, c.width - 1), y = std::clamp(int(p.y), 0, c.height - 1);
        if (!c.covered(x, y)) continue;
        if (c.detail(x, y) >= 0.999f) ++on_red;
        bool black = true;  // the whole neighbourhood unpainted: the stroke's own width is no excuse
        for (int dy = -3; dy <= 3; ++dy)
          for (int dx = -3; dx <= 3; ++dx)
            black = black && c.detail(std::clamp(x + dx, 0, c.width - 1), std::clamp(y + dy, 0, c.height - 1)) <= 0.001f;
        on_black += black;
      }
  }
  EXPECT_GT(on_red, 1000u);
  EXPECT_EQ(on_black, 0u);
  EXPECT_EQ(art.report.layers.at("outline").strokes, 1u);
}

TEST(PeninkHatching, ShadowStrokesStayInsideTheShadowMask) {
  const Mesh sphere = test::make_uv_sphere();
  const CanvasResult canvas = test::penink_canvas(sphere, 256);
  const SurfaceDomain domain = penink_domain(sphere, nullptr);
  Image<uint8_t> mask(256, 256, 0);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 110; ++x) mask(x, y) = 1;
  PeninkPlugins plugins;
  plugins.shadow = &mask;
  const PeninkResult art = render_penink(sphere, canvas, domain, PeninkParams{}, plugins, 2);
  EXPECT_GT(art.report.layers.at("shadow").strokes, 10u);
  for (const DrawingGroup& group : art.drawing.groups) {
    if (group.id.find("shadow") == std::string::npos) continue;
    for (const InkPolygon& polygon : group.polygons)
      for (glm::vec2 p : polygon.points) EXPECT_LT(p.x, 110.0f + 3.0f);
  }
  const PeninkResult plain = render_penink(sphere, canvas, domain, PeninkParams{}, {}, 2);
  EXPECT_EQ(plain.report.layers.at("shadow").strokes, 0u);
}

}  // namespace
}  // namespace relievo
