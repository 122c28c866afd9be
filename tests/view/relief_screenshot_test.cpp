// relievo-view in relief mode, under xvfb-run, on maps baked from stroke meshes built in code.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "compose/bake.h"
#include "compose/srgb.h"
#include "compose/stroke_domes.h"
#include "core/file_io.h"
#include "core/report.h"
#include "helpers.h"
#include "render/material.h"
#include "render/preview.h"
#include "render/shadow_march.h"
#include "viewer_run.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 256, kHeight = 192;

/// Two domes on a 256×192 canvas: a low wide one and a tall narrow one that casts shadows.
ReliefMaps two_dome_maps() {
  const float aspect = float(kHeight) / float(kWidth);
  const std::vector<StrokeMesh> meshes = {
      test::make_dome({0.32f, 0.5f * aspect}, 0.2f, 0.06f, {0.75f, 0.45f, 0.3f}, 16, 64, 2.0f, 0),
      test::make_dome({0.75f, 0.5f * aspect}, 0.1f, 0.12f, {0.35f, 0.5f, 0.7f}, 16, 64, 1.0f, 1)};
  return bake(compose(meshes, {kWidth, kHeight}));
}

/// A generate output folder of `maps`; with `light_size`, its report's parameters set the preview's.
fs::path write_folder(const std::string& name, const ReliefMaps& maps, const std::string& style,
                      std::optional<float> light_size = std::nullopt) {
  const fs::path dir = test::output_dir(name);
  write_relief_maps(maps, dir);
  nlohmann::json report = {{"maps", {{"height_scale", maps.height_scale}}}, {"style", style}};
  if (light_size) report["parameters"] = {{"preview", {{"light_size", *light_size}}}};
  write_json(dir / "report.json", report);
  return dir;
}

Image<Rgba8> screenshot(const fs::path& folder, const std::string& light, const fs::path& png,
                        const std::string& extra = "") {
  const test::ViewRun run = test::run_view(
      test::quoted(folder) + " --mode relief --light " + light + " --size " + std::to_string(kWidth) + "x" +
          std::to_string(kHeight) + " --screenshot " + test::quoted(png) + " " + extra,
      png.string() + ".log");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return read_png_rgba(png);
}

TEST(ReliefScreenshot, SlopesFacingTheLightAreBrighter) {
  RELIEVO_REQUIRE_XVFB();
  const ReliefMaps maps = two_dome_maps();
  const fs::path folder = write_folder("relief_light_sides", maps, "clay");
  const Image<Rgba8> left = screenshot(folder, "-0.8,0,0.4", folder / "left.png");
  const Image<Rgba8> right = screenshot(folder, "0.8,0,0.4", folder / "right.png");
  ASSERT_EQ(left.width, kWidth);
  ASSERT_EQ(left.height, kHeight);
  // The wide dome spans x ∈ [0.12, 0.52] canvas widths, i.e. pixels [31, 133], centre 82.
  const int cy = kHeight / 2, cx = int(0.32f * kWidth);
  const float left_lit_west = test::mean_luma(left, cx - 40, cy - 10, cx - 15, cy + 10);
  const float left_lit_east = test::mean_luma(left, cx + 15, cy - 10, cx + 40, cy + 10);
  const float right_lit_west = test::mean_luma(right, cx - 40, cy - 10, cx - 15, cy + 10);
  const float right_lit_east = test::mean_luma(right, cx + 15, cy - 10, cx + 40, cy + 10);
  EXPECT_GT(left_lit_west, left_lit_east + 15.0f) << "light on the left: the west flank faces it";
  EXPECT_GT(right_lit_east, right_lit_west + 15.0f) << "light on the right: the east flank faces it";
  // Moving the light changes each flank the opposite way.
  EXPECT_GT(left_lit_west, right_lit_west);
  EXPECT_GT(right_lit_east, left_lit_east);
}

/// The relief screenshot of `maps` beside render_preview's picture with the same light (of size
/// `light_size`; none = the viewer's default, the preview's): lit pixels (facing the light and not in the
/// height field's shadow, by the CPU maths of shading.h) and every pixel differ little, and the shadows
/// fall on the same pixels.
void expect_screenshot_matches_preview(const ReliefMaps& maps, std::optional<float> light_size) {
  for (const Style style : {Style::clay, Style::oil, Style::bronze}) {
    const std::string name(style_name(style));
    const std::string size = light_size ? "_size_" + std::to_string(*light_size) : "";
    const fs::path folder = write_folder("relief_matches_preview_" + name + size, maps, name, light_size);
    const glm::vec3 offset(-0.5f, 0.3f, 0.35f);
    PreviewParams params;
    params.light = light_from_offset(offset, maps.aspect);
    if (light_size) params.light_size = *light_size;
    const Material material = material_preset(style).shading;
    const Preview preview = render_preview(maps, material, params);
    write_png(folder / "preview.png", preview.image);
    const Image<Rgba8> shot =
        screenshot(folder, "-0.5,0.3,0.35", folder / "relief.png", "--material " + name);
    ASSERT_EQ(shot.width, preview.image.width);
    ASSERT_EQ(shot.height, preview.image.height);

    Image<float> heights(maps.height.width, maps.height.height);
    for (int j = 0; j < heights.height; ++j)
      for (int i = 0; i < heights.width; ++i) heights(i, j) = maps.height_at(i, j);
    const ShadowMarcher marcher(heights, maps.cell, maps.aspect, maps.height_scale, params.light_size);
    double lit_sum = 0.0, all_sum = 0.0;
    size_t lit = 0, shadowed = 0, flips = 0;
    for (int j = 0; j < shot.height; ++j)
      for (int i = 0; i < shot.width; ++i) {
        const Rgba8 a = shot(i, j);
        const Rgb8 b = preview.image(i, j);
        const double diff = (std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b)) / 3.0;
        all_sum += diff;
        flips += diff > 40.0;
        const glm::vec3 p((float(i) + 0.5f) * maps.cell, maps.aspect - (float(j) + 0.5f) * maps.cell,
                          heights(i, j));
        const glm::vec3 n = glm::normalize(glm::vec3(maps.normal(i, j)) / 255.0f * 2.0f - 1.0f);
        const glm::vec3 l = glm::normalize(params.light - p);
        if (glm::dot(n, l) <= 0.0f || marcher.visibility_plain(p, params.light, params.shadow_max) == 0.0f) {
          ++shadowed;
          continue;
        }
        lit_sum += diff;
        ++lit;
      }
    ASSERT_GT(lit, size_t(shot.width * shot.height / 2));
    EXPECT_GT(shadowed, 50u) << "the tall dome should cast a shadow in this set-up";
    EXPECT_LT(lit_sum / double(lit), 8.0) << name << size << ": mean abs difference on lit pixels, of 255";
    EXPECT_LT(all_sum / double(shot.width * shot.height), 8.0) << name << size << ": over every pixel";
    // A shadow cast elsewhere (a light of another size: 100–160 pixels here) shows as pixels far apart.
    EXPECT_LE(flips, 20u) << name << size << ": pixels differing by more than 40 of 255";
  }
}

TEST(ReliefScreenshot, MatchesTheCpuPreviewOnLitPixels) {
  RELIEVO_REQUIRE_XVFB();
  const ReliefMaps maps = two_dome_maps();
  expect_screenshot_matches_preview(maps, std::nullopt);  // the preview's soft light, the default
  expect_screenshot_matches_preview(maps, 0.0f);          // a point light (formula 2)
}

TEST(ReliefScreenshot, SelfShadowingDarkensTheCanvasBehindTheTallDome) {
  RELIEVO_REQUIRE_XVFB();
  const ReliefMaps maps = two_dome_maps();
  const fs::path folder = write_folder("relief_shadow_toggle", maps, "clay");
  const Image<Rgba8> shadowed = screenshot(folder, "-1.5,0,0.3", folder / "shadowed.png");
  const Image<Rgba8> unshadowed = screenshot(folder, "-1.5,0,0.3", folder / "unshadowed.png", "--no-shadows");
  // Canvas just east of the tall dome (x = 0.75 + 0.1 canvas widths) lies in its shadow; the canvas west of
  // the wide dome faces the light, lit either way.
  const int cy = kHeight / 2, east = int(0.88f * kWidth), west = int(0.06f * kWidth);
  EXPECT_LT(test::mean_luma(shadowed, east - 3, cy - 3, east + 3, cy + 3),
            test::mean_luma(unshadowed, east - 3, cy - 3, east + 3, cy + 3) - 15.0f);
  EXPECT_NEAR(test::mean_luma(shadowed, west - 3, cy - 3, west + 3, cy + 3),
              test::mean_luma(unshadowed, west - 3, cy - 3, west + 3, cy + 3), 1.0f);
}

/// Rows of column x whose pixel is the tall dome's blue.
int blue_rows(const Image<Rgba8>& image, int x) {
  int rows = 0;
  for (int y = 0; y < image.height; ++y) rows += int(image(x, y).b) > int(image(x, y).r) + 20;
  return rows;
}

TEST(ReliefScreenshot, TiltedViewsShowTheDomesStandingUp) {
  RELIEVO_REQUIRE_XVFB();
  const ReliefMaps maps = two_dome_maps();
  const fs::path folder = write_folder("relief_tilted", maps, "clay");
  const Image<Rgba8> top = screenshot(folder, "0,0,1", folder / "top.png");
  const Image<Rgba8> tilted = screenshot(folder, "0,0,1", folder / "tilted.png", "--tilt 0,-40");
  // Seen 40° off vertical, a flat picture of the tall dome (radius 0.1, height 0.12) would shrink to
  // cos 40° = 0.77 of its height on screen; standing up, its flank and top add height back (≈ 0.93).
  const int x = int(0.75f * kWidth);
  const int top_rows = blue_rows(top, x), tilted_rows = blue_rows(tilted, x);
  EXPECT_NEAR(top_rows, 0.2f * kWidth, 3.0f);
  EXPECT_GT(float(tilted_rows), 0.86f * float(top_rows)) << "top " << top_rows << ", tilted " << tilted_rows;
  EXPECT_LT(float(tilted_rows), 1.0f * float(top_rows));
}

TEST(ReliefScreenshot, AStillLightCostsOneShadowPassAMovingOneCoarsePasses) {
  RELIEVO_REQUIRE_XVFB();
  const ReliefMaps maps =
      bake(compose({test::make_dome({0.5f, 0.5f}, 0.2f, 0.1f)}, {600, 600}));  // coarse grid 300²
  const fs::path folder = write_folder("relief_shadow_passes", maps, "clay");
  const auto passes = [&](const std::string& extra) {
    const fs::path png = folder / "shot.png";
    const test::ViewRun run =
        test::run_view(test::quoted(folder) + " --size 200x200 --frames 6 --light -0.5,0,0.4 " + extra +
                           " --screenshot " + test::quoted(png),
                       folder / "run.log");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return read_json(folder / "shot.json")["shadow_passes"];
  };
  const nlohmann::json still = passes(""), moving = passes("--moving-light");
  EXPECT_EQ(still["full"], 1);
  EXPECT_EQ(still["coarse"], 0);
  EXPECT_EQ(moving["full"], 1) << "the first frame";
  EXPECT_EQ(moving["coarse"], 5) << "then one coarse pass per frame while the light moves";
}

TEST(ReliefScreenshot, SameInputGivesTheSameBytes) {
  RELIEVO_REQUIRE_XVFB();
  const ReliefMaps maps = two_dome_maps();
  const fs::path folder = write_folder("relief_determinism", maps, "oil");
  screenshot(folder, "0.2,0.4", folder / "a.png");
  screenshot(folder, "0.2,0.4", folder / "b.png");
  EXPECT_EQ(read_file(folder / "a.png"), read_file(folder / "b.png"));
}

}  // namespace
}  // namespace relievo
