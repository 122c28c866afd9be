// The chart controls the colours of a painted relief: with blend 0 every stroke colour and every vertex
// colour of the stroke meshes (before the material styles them) is exactly a chart colour; a one-colour
// chart paints every painted albedo pixel in that colour; without a palette nothing changes.
#include "palette/apply_palette.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/srgb.h"
#include "helpers.h"
#include "palette/builtin_charts.h"
#include "pipeline/pipeline.h"

namespace relievo {
namespace {

// A sphere whose vertex colours sweep the hues, painted with them (albedo from the vertex colours).
const Mesh& rainbow_sphere() {
  static const Mesh mesh = [] {
    Mesh m = test::make_sphere(1.0f, 16, 32, false);
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const glm::vec3 p = m.positions[i];
      m.colors[i] = glm::vec4(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.5f - 0.4f * p.x, 1.0f);
    }
    return m;
  }();
  return mesh;
}

PipelineParams small_params(Style style) {
  PipelineParams params;
  params.style = style;
  params.canvas.width = 96;
  params.canvas.albedo_source = AlbedoSource::vertex;
  params.material = material_preset(style);
  return params;
}

using Key = std::tuple<float, float, float>;
Key key(glm::vec3 c) {
  return {c.r, c.g, c.b};
}

std::set<Key> chart_linear_colors(const ColorChart& chart) {
  std::set<Key> colors;
  for (const ChartColor& c : chart.colors) colors.insert(key(linear_in_gamut(c.lab)));
  return colors;
}

TEST(ApplyPalette, EveryMeshColourIsAChartColour) {
  PipelineParams params = small_params(Style::oil);
  params.palette.chart = "monet";
  resolve_palette(&params.palette);
  params.palette.mood.energetic = 0.5f;
  const PipelineResult run = run_pipeline(rainbow_sphere(), params, {.until = Stage::meshes});
  ASSERT_TRUE(run.palette.applied);
  const std::set<Key> chart = chart_linear_colors(run.palette.chart);
  ASSERT_EQ(chart.size(), 8u);
  for (const Stroke& s : run.strokes.strokes) EXPECT_TRUE(chart.count(key(s.color)));
  size_t vertices = 0;
  std::set<Key> used;
  for (const StrokeMesh& mesh : run.meshing.meshes)
    for (const glm::vec3& c : mesh.colors) {
      ++vertices;
      used.insert(key(c));
      ASSERT_TRUE(chart.count(key(c))) << "vertex colour off the chart";
    }
  EXPECT_GT(vertices, 100u);
  EXPECT_GE(used.size(), 3u) << "a many-coloured model uses several chart colours";
  size_t uses = 0;
  for (size_t u : run.palette.uses) uses += u;
  EXPECT_EQ(uses, run.strokes.strokes.size());
}

TEST(ApplyPalette, DisabledColoursAreNeverPainted) {
  PipelineParams params = small_params(Style::oil);
  params.palette.colors = builtin_chart("spring");
  for (size_t k = 2; k < params.palette.colors.colors.size(); ++k)
    params.palette.colors.colors[k].enabled = false;
  const PipelineResult run = run_pipeline(rainbow_sphere(), params, {.until = Stage::strokes});
  ColorChart kept = run.palette.chart;
  kept.colors.resize(2);
  const std::set<Key> allowed = chart_linear_colors(kept);
  for (const Stroke& s : run.strokes.strokes) ASSERT_TRUE(allowed.count(key(s.color)));
  for (const Group& g : run.strokes.groups) ASSERT_TRUE(allowed.count(key(g.mean_color)));
  for (size_t k = 2; k < run.palette.uses.size(); ++k) EXPECT_EQ(run.palette.uses[k], 0u);
}

TEST(ApplyPalette, OneColourChartPaintsEveryAlbedoPixel) {
  PipelineParams params = small_params(Style::clay);
  params.material.tint_amount = 0.0f;  // the material keeps the stroke colours as they are
  params.palette.colors.colors = {{Lab(55.0f, 40.0f, 30.0f), 1.0f, "terracotta"}};
  const PipelineResult run = run_pipeline(rainbow_sphere(), params);
  const Rgb8 expected = to_srgb8(linear_in_gamut(Lab(55.0f, 40.0f, 30.0f)));
  size_t painted = 0;
  for (size_t k = 0; k < run.relief.painted.pixels.size(); ++k) {
    if (!run.relief.painted.pixels[k]) continue;
    ++painted;
    EXPECT_EQ(to_srgb8(run.relief.color.pixels[k]), expected);
  }
  EXPECT_GT(painted, 500u);
  size_t albedo_hits = 0;
  for (const Rgb8& p : run.maps.albedo.pixels) albedo_hits += p == expected;
  EXPECT_GT(albedo_hits, 500u);
}

TEST(ApplyPalette, BlendKeepsAShareOfTheSampledColour) {
  PipelineParams plain = small_params(Style::oil);
  const PipelineResult sampled = run_pipeline(rainbow_sphere(), plain, {.until = Stage::strokes});
  PipelineParams params = plain;
  params.palette.chart = "night";
  params.palette.blend = 0.25f;
  const PipelineResult blended = run_pipeline(rainbow_sphere(), params, {.until = Stage::strokes});
  ASSERT_EQ(blended.strokes.strokes.size(), sampled.strokes.strokes.size()) << "the palette moves no stroke";
  const ColorChart chart = builtin_chart("night");
  for (size_t i = 0; i < sampled.strokes.strokes.size(); i += 7) {
    const glm::vec3 s = sampled.strokes.strokes[i].color, b = blended.strokes.strokes[i].color;
    EXPECT_EQ(blended.strokes.strokes[i].position, sampled.strokes.strokes[i].position);
    // b = 0.75 chart + 0.25 s: the chart colour it came from is (b − 0.25 s) / 0.75.
    const glm::vec3 target = (b - 0.25f * s) / 0.75f;
    float best = 1e9f;
    for (const ChartColor& c : chart.colors)
      best = std::min(best, glm::length(target - linear_in_gamut(c.lab)));
    EXPECT_LT(best, 1e-4f);
  }
}

TEST(ApplyPalette, WithoutAPaletteNothingChanges) {
  PipelineParams params = small_params(Style::oil);
  ASSERT_FALSE(params.palette.active());
  const PipelineResult a = run_pipeline(rainbow_sphere(), params, {.until = Stage::strokes});
  EXPECT_FALSE(a.palette.applied);
  StrokeSet copy = a.strokes;
  const PaletteReport report = apply_palette(PaletteParams{}, &copy);
  EXPECT_FALSE(report.applied);
  for (size_t i = 0; i < copy.strokes.size(); ++i)
    EXPECT_EQ(copy.strokes[i].color, a.strokes.strokes[i].color);
}

TEST(ApplyPalette, AMoodAloneShiftsTheSampledColours) {
  PipelineParams params = small_params(Style::oil);
  const PipelineResult plain = run_pipeline(rainbow_sphere(), params, {.until = Stage::strokes});
  params.palette.mood.energetic = -0.8f;
  const PipelineResult sad = run_pipeline(rainbow_sphere(), params, {.until = Stage::strokes});
  double before = 0.0, after = 0.0;
  for (size_t i = 0; i < plain.strokes.strokes.size(); ++i) {
    before += lch_from_lab(lab_from_linear(plain.strokes.strokes[i].color)).y;
    after += lch_from_lab(lab_from_linear(sad.strokes.strokes[i].color)).y;
  }
  EXPECT_LT(after, 0.5 * before) << "depressed greys the colours";
}

}  // namespace
}  // namespace relievo
