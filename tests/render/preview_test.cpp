#include "render/preview.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "compose/stroke_domes.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/srgb.h"
#include "render/material.h"
#include "render/shadow_march.h"

namespace relievo {
namespace {

ReliefMaps dome_maps(float height, int size = 128) {
  const std::vector<StrokeMesh> meshes = {
      test::make_dome({0.5f, 0.5f}, 0.2f, height, glm::vec3(0.6f), 16, 64)};
  return bake(compose(meshes, {size, size}));
}

float luminance(Rgb8 c) {
  return 0.2126f * float(c.r) + 0.7152f * float(c.g) + 0.0722f * float(c.b);
}

TEST(ShadePoint, LambertAndHighlights) {
  const Material m{0.2f, 0.8f, 0.5f, 20.0f, 0.0f};
  const glm::vec3 up(0, 0, 1), albedo(0.5f, 0.4f, 0.3f);
  // Light from the normal: ambient + diffuse, plus a full white highlight.
  const glm::vec3 c = shade_point(albedo, up, up, up, 1.0f, m);
  EXPECT_NEAR(c.r, 0.5f * (0.2f + 0.8f) + 0.5f, 1e-5f);
  // In shadow only the ambient term remains.
  const glm::vec3 s = shade_point(albedo, up, up, up, 0.0f, m);
  EXPECT_NEAR(s.g, 0.4f * 0.2f, 1e-6f);
  // Grazing light is darker than frontal light.
  const glm::vec3 grazing = glm::normalize(glm::vec3(1, 0, 0.2f));
  EXPECT_LT(shade_point(albedo, up, grazing, up, 1.0f, m).r, c.r);
  // Metallic highlights take the albedo's colour.
  Material metal = m;
  metal.metallic = 1.0f;
  const glm::vec3 mc = shade_point(albedo, up, up, up, 1.0f, metal);
  EXPECT_NEAR(mc.b, 0.3f * (0.2f + 0.8f) + 0.5f * 0.3f, 1e-5f);
  EXPECT_GT(mc.r - mc.b, c.r - c.b);
}

TEST(ShadowMarcher, EqualsThePlainMarchSampleForSample) {
  // Random bumpy fields (domes of many sizes) and lights from every side, high and low.
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const ReliefMaps maps =
        bake(compose(test::make_random_domes(60, seed, 0.8f, 0.01f, 0.08f, 1.0f), {120, 96}));
    Image<float> heights(maps.height.width, maps.height.height);
    float top = 0.0f;
    for (size_t k = 0; k < heights.pixels.size(); ++k) {
      heights.pixels[k] = float(maps.height.pixels[k]) / 65535.0f * maps.height_scale;
      top = std::max(top, heights.pixels[k]);
    }
    const ShadowMarcher marcher(heights, maps.cell, maps.aspect, top);
    const auto reference_height = [&](glm::vec2 xy) {
      return sample_bilinear(heights, glm::vec2(xy.x / maps.cell, (maps.aspect - xy.y) / maps.cell));
    };
    Rng rng(seed, 3);
    int shadowed = 0, compared = 0, formula_disagreements = 0;
    for (int n = 0; n < 4000; ++n) {
      const int i = int(rng.below(uint32_t(heights.width))), j = int(rng.below(uint32_t(heights.height)));
      const glm::vec3 p((float(i) + 0.5f) * maps.cell, maps.aspect - (float(j) + 0.5f) * maps.cell,
                        heights(i, j));
      const float angle = rng.uniform(0.0f, 6.2831853f);
      const glm::vec3 light = light_from_offset(
          {1.5f * std::cos(angle), 1.5f * std::sin(angle), rng.uniform(0.05f, 2.0f)}, maps.aspect);
      const int shadow_max = n % 3 == 0 ? 16 : 256;  // also when the step cap makes steps longer than a texel
      const float expected = marcher.visibility_plain(p, light, shadow_max);
      ASSERT_EQ(marcher.visibility(p, light, shadow_max), expected) << seed << " " << n;
      // The plain march is formula 2 as shading.h writes it, up to where float rounding lands a sample.
      formula_disagreements +=
          light_visibility(reference_height, p, light, top, maps.cell, shadow_max) != expected;
      shadowed += expected == 0.0f;
      ++compared;
    }
    EXPECT_LE(formula_disagreements, compared / 500);
    EXPECT_GT(shadowed, compared / 20);  // the test sees both outcomes
    EXPECT_LT(shadowed, compared - compared / 20);
  }
}

TEST(Preview, SlopesFacingTheLightAreBrighter) {
  const ReliefMaps maps = dome_maps(0.05f);
  PreviewParams params;
  params.light = light_from_offset({-1.0f, 0.0f, 0.5f}, maps.aspect);  // from the left
  const Preview preview = render_preview(maps, material_preset(Style::clay).shading, params);
  ASSERT_EQ(preview.image.width, 128);
  // Left flank of the dome (facing the light) against the right flank.
  EXPECT_GT(luminance(preview.image(64 - 20, 64)), luminance(preview.image(64 + 20, 64)) + 20.0f);
  params.light = light_from_offset({1.0f, 0.0f, 0.5f}, maps.aspect);  // from the right
  const Preview mirrored = render_preview(maps, material_preset(Style::clay).shading, params);
  EXPECT_LT(luminance(mirrored.image(64 - 20, 64)), luminance(mirrored.image(64 + 20, 64)) - 20.0f);
}

TEST(Preview, TallDomeCastsAShadowOnTheCanvas) {
  const ReliefMaps maps = dome_maps(0.2f);
  PreviewParams params;
  params.light = light_from_offset({-2.0f, 0.0f, 0.4f}, maps.aspect);  // low, from the left
  const Material clay = material_preset(Style::clay).shading;
  const Preview shadowed = render_preview(maps, clay, params);
  params.self_shadowing = false;
  const Preview unshadowed = render_preview(maps, clay, params);
  EXPECT_GT(shadowed.report.shadowed_pixels, 100u);
  EXPECT_EQ(unshadowed.report.shadowed_pixels, 0u);
  // Canvas just right of the dome lies in its shadow: only the ambient term is left.
  const int x = 64 + 28, y = 64;
  EXPECT_LT(luminance(shadowed.image(x, y)), luminance(unshadowed.image(x, y)) - 15.0f);
  // Canvas left of the dome is lit either way.
  EXPECT_EQ(shadowed.image(64 - 28, y), unshadowed.image(64 - 28, y));
}

TEST(Preview, FlatCanvasMatchesTheFormula) {
  const ReliefMaps maps = bake(compose(std::vector<StrokeMesh>{}, {32, 32}));
  PreviewParams params;
  params.light = {0.5f, 0.5f, 1.0f};
  const Material oil = material_preset(Style::oil).shading;
  const Preview preview = render_preview(maps, oil, params);
  for (int j = 0; j < 32; j += 5)
    for (int i = 0; i < 32; i += 3) {
      const glm::vec3 p((float(i) + 0.5f) / 32.0f, 1.0f - (float(j) + 0.5f) / 32.0f, 0.0f);
      const glm::vec3 albedo = from_srgb8(maps.albedo(i, j));
      const glm::vec3 n =
          glm::normalize(glm::vec3(maps.normal(i, j)) / 255.0f * 2.0f - 1.0f);  // (128,128,255)
      const glm::vec3 expected =
          shade_point(albedo, n, glm::normalize(params.light - p), {0, 0, 1}, 1.0f, oil);
      EXPECT_EQ(preview.image(i, j), to_srgb8(expected));
    }
}

TEST(Preview, OilIsGlossierThanClay) {
  ReliefMaps maps = dome_maps(0.03f);
  // Same albedo for both materials: compare the brightest highlight.
  PreviewParams params;
  params.light = light_from_offset({0.0f, 0.0f, 1.0f}, maps.aspect);
  const Preview oil = render_preview(maps, material_preset(Style::oil).shading, params);
  const Preview clay = render_preview(maps, material_preset(Style::clay).shading, params);
  float oil_peak = 0.0f, clay_peak = 0.0f;
  for (size_t k = 0; k < oil.image.pixels.size(); ++k) {
    oil_peak = std::max(oil_peak, luminance(oil.image.pixels[k]));
    clay_peak = std::max(clay_peak, luminance(clay.image.pixels[k]));
  }
  EXPECT_GT(oil_peak, clay_peak + 15.0f);
}

TEST(Preview, DeterministicAndValidated) {
  const ReliefMaps maps = dome_maps(0.05f, 64);
  const Material m = material_preset(Style::bronze).shading;
  EXPECT_EQ(render_preview(maps, m).image.pixels, render_preview(maps, m).image.pixels);
  PreviewParams bad;
  bad.shadow_max = 0;
  EXPECT_THROW(render_preview(maps, m, bad), InputError);
  EXPECT_THROW(render_preview(ReliefMaps{}, m), InputError);
}

TEST(Turntable, LightCirclesTheCanvasCentre) {
  const glm::vec3 light = light_from_offset({-0.6f, 0.3f, 0.7f}, 0.75f);
  const std::vector<glm::vec3> lights = turntable_lights(light, 0.75f, 8);
  ASSERT_EQ(lights.size(), 8u);
  EXPECT_EQ(lights[0], light);
  const glm::vec2 centre(0.5f, 0.375f);
  const float radius = glm::length(glm::vec2(light) - centre);
  for (size_t k = 0; k < lights.size(); ++k) {
    EXPECT_NEAR(glm::length(glm::vec2(lights[k]) - centre), radius, 1e-5f);
    EXPECT_FLOAT_EQ(lights[k].z, 0.7f);
    const glm::vec2 a = glm::vec2(lights[k]) - centre, b = glm::vec2(lights[(k + 1) % 8]) - centre;
    const float turn = std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));  // counter-clockwise: positive
    EXPECT_NEAR(turn, std::numbers::pi_v<float> / 4.0f, 1e-4f);
  }
  EXPECT_TRUE(turntable_lights(light, 1.0f, 0).empty());
  const glm::vec3 overhead = turntable_lights({0.5f, 0.5f, 1.0f}, 1.0f, 4)[1];
  EXPECT_NEAR(overhead.x, 0.5f, 1e-6f);
  EXPECT_NEAR(overhead.y, 1.0f, 1e-6f);
}

TEST(MaterialPreset, StylesDifferAsThePaperSays) {
  const MaterialPreset oil = material_preset(Style::oil), clay = material_preset(Style::clay);
  const MaterialPreset bronze = material_preset(Style::bronze), stone = material_preset(Style::stone);
  EXPECT_GT(oil.shading.shininess, clay.shading.shininess);  // glossy vs matte
  EXPECT_GT(oil.shading.specular, 5.0f * clay.shading.specular);
  EXPECT_EQ(bronze.shading.metallic, 1.0f);  // metallic
  EXPECT_EQ(bronze.pbr_metallic, 1.0f);
  EXPECT_GT(stone.pbr_roughness, oil.pbr_roughness);  // rough
  EXPECT_GT(clay.pbr_roughness, oil.pbr_roughness);
  EXPECT_EQ(styled_albedo(oil, glm::vec3(0.1f, 0.2f, 0.3f)), glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(styled_albedo(bronze, glm::vec3(0.0f)), bronze.tint * bronze.tint_amount);
}

}  // namespace
}  // namespace relievo
