#include "compose/bake.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "compose/stroke_domes.h"
#include "core/error.h"
#include "core/png.h"
#include "core/rng.h"
#include "core/srgb.h"
#include "helpers.h"

namespace relievo {
namespace {

Relief sample_relief(int width = 160, int height = 120) {
  return compose(test::make_random_domes(30, 21, float(height) / float(width)), {width, height});
}

TEST(Bake, HeightEqualsComposedMeshesWithinOneStep) {
  const Relief relief = sample_relief();
  const ReliefMaps maps = bake(relief);
  ASSERT_EQ(maps.height.width, 160);
  ASSERT_EQ(maps.height.height, 120);
  EXPECT_FLOAT_EQ(maps.height_scale, relief.report.height_max);
  const float step = maps.height_scale / 65535.0f;
  Rng rng(8);
  for (int n = 0; n < 3000; ++n) {
    const int i = int(rng.below(160)), j = int(rng.below(120));
    const glm::vec2 xy = relief.pixel_to_relief({float(i) + 0.5f, float(j) + 0.5f});
    float expected = 0.0f;
    for (const StrokeMesh& m : relief.meshes) expected = std::max(expected, surface_height(m, xy));
    // One quantisation step, plus the rasterizer's 1/256-pixel vertex snapping on slopes below 2.
    EXPECT_NEAR(maps.height_at(i, j), expected, step + 2.0f * relief.cell / 100.0f) << i << "," << j;
  }
}

TEST(Bake, NormalsAgreeWithFiniteDifferences) {
  const Relief relief = sample_relief();
  const ReliefMaps maps = bake(relief);
  const float cell = maps.cell;
  double worst_degrees = 0.0;
  for (int j = 1; j + 1 < maps.height.height; ++j) {
    for (int i = 1; i + 1 < maps.height.width; ++i) {
      // Central differences of the decoded 16-bit map, in relief units on both axes.
      const float dx = (maps.height_at(i + 1, j) - maps.height_at(i - 1, j)) / (2.0f * cell);
      const float dy = (maps.height_at(i, j - 1) - maps.height_at(i, j + 1)) / (2.0f * cell);
      const glm::vec3 expected = glm::normalize(glm::vec3(-dx, -dy, 1.0f));
      const glm::vec3 decoded = glm::normalize(glm::vec3(maps.normal(i, j)) / 255.0f * 2.0f - 1.0f);
      const double degrees =
          std::acos(std::clamp(double(glm::dot(expected, decoded)), -1.0, 1.0)) * 180.0 / std::numbers::pi;
      worst_degrees = std::max(worst_degrees, degrees);
    }
  }
  // 8-bit encoding: each component within 1/255, i.e. well under 1 degree.
  EXPECT_LT(worst_degrees, 1.0);
}

TEST(Bake, NormalsTiltAwayFromTheCrest) {
  const Relief relief = compose(
      std::vector<StrokeMesh>{test::make_dome({0.5f, 0.5f}, 0.3f, 0.1f, glm::vec3(1), 16, 64)}, {100, 100});
  const ReliefMaps maps = bake(relief);
  const glm::vec3 right = glm::vec3(maps.normal(70, 50)) / 255.0f * 2.0f - 1.0f;  // x > centre
  const glm::vec3 top =
      glm::vec3(maps.normal(50, 30)) / 255.0f * 2.0f - 1.0f;  // row above: relief y > centre
  EXPECT_GT(right.x, 0.1f);
  EXPECT_NEAR(right.y, 0.0f, 0.05f);
  EXPECT_GT(top.y, 0.1f);
  EXPECT_NEAR(top.x, 0.0f, 0.05f);
  EXPECT_EQ(maps.normal(2, 2), Rgb8(128, 128, 255));  // flat canvas
}

TEST(Bake, AlbedoIsTheTopPaintInSrgb) {
  const Relief relief = sample_relief();
  const ReliefMaps maps = bake(relief);
  for (int j = 0; j < maps.height.height; j += 7)
    for (int i = 0; i < maps.height.width; i += 5) {
      EXPECT_EQ(maps.albedo(i, j), to_srgb8(relief.color(i, j)));
      EXPECT_EQ(maps.painted(i, j), relief.painted(i, j));
    }
  EXPECT_NEAR(srgb_decode(srgb_encode(0.3f)), 0.3f, 1e-6f);
  EXPECT_EQ(to_srgb8(glm::vec3(0.5f)).r, 188);  // the standard curve: 0.5 linear is 188/255 encoded
}

TEST(Bake, ReportMeasuresPaintedPixels) {
  const Relief relief = sample_relief();
  const ReliefMaps maps = bake(relief);
  EXPECT_EQ(maps.report.painted_pixels, relief.report.painted_pixels);
  EXPECT_NEAR(maps.report.height_mean, relief.report.height_mean, maps.height_scale / 65535.0f);
  EXPECT_NEAR(maps.report.height_max, relief.report.height_max, maps.height_scale / 65535.0f);
}

TEST(Bake, OtherResolutionResamples) {
  const Relief relief = sample_relief(100, 50);
  BakeParams params;
  params.resolution = 200;
  const ReliefMaps maps = bake(relief, params);
  EXPECT_EQ(maps.height.width, 200);
  EXPECT_EQ(maps.height.height, 100);
  EXPECT_FLOAT_EQ(maps.cell, 1.0f / 200.0f);
  EXPECT_NEAR(maps.report.height_mean, relief.report.height_mean, 0.1f * relief.report.height_mean);
}

TEST(Bake, FlatReliefHasUnitScale) {
  const ReliefMaps maps = bake(compose(std::vector<StrokeMesh>{}, {16, 16}));
  EXPECT_EQ(maps.height_scale, 1.0f);
  for (uint16_t v : maps.height.pixels) EXPECT_EQ(v, 0);
  EXPECT_THROW(bake(Relief{}), InputError);
}

TEST(Bake, WritesTheThreeMaps) {
  const std::filesystem::path dir = test::output_dir("bake_maps");
  const ReliefMaps maps = bake(sample_relief());
  write_relief_maps(maps, dir);
  const Image<uint16_t> height = read_png16(dir / "height.png");
  EXPECT_EQ(height.pixels, maps.height.pixels);
  const Image<Rgba8> normal = read_png_rgba(dir / "normal.png");
  EXPECT_EQ(normal.width, maps.normal.width);
  EXPECT_EQ(Rgb8(normal.pixels[77]), maps.normal.pixels[77]);
  EXPECT_TRUE(std::filesystem::exists(dir / "albedo.png"));
}

}  // namespace
}  // namespace relievo
