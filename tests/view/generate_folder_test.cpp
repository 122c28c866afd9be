// relievo-view on real `relievo generate` output folders, and the viewer's in-memory pipeline against them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/png.h"
#include "helpers.h"
#include "mesh/load.h"
#include "render/shading.h"
#include "view/pipeline.h"
#include "view/scene.h"
#include "viewer_run.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

/// A generate folder of the half-red sphere, one per test (CTest runs tests in parallel processes).
fs::path sphere_folder() {
  const fs::path folder = [] {
    const std::string test_name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir = test::output_dir("generate_sphere_" + test_name);
    test::write_ply(dir / "sphere.ply", test::make_sphere(1.0f, 32, 64, true));
    const std::string command = std::string(RELIEVO_EXE) + " generate " + test::quoted(dir / "sphere.ply") +
                                " -o " + test::quoted(dir / "out") +
                                " --style oil --size 160 --light -0.5,0.4,0.5 -q > " +
                                test::quoted(dir / "generate.log") + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << "relievo generate failed, see " << dir / "generate.log";
    return dir / "out";
  }();
  return folder;
}

TEST(GenerateFolder, ReliefScreenshotMatchesPreviewPng) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path folder = sphere_folder();
  const fs::path png = folder.parent_path() / "relief.png";
  const view::Scene scene = view::load_scene(folder);
  ASSERT_TRUE(scene.has_relief());
  const int w = scene.relief.height.width, h = scene.relief.height.height;
  // No --light: the viewer takes the preview's light from report.json, and its material from the parameters.
  const test::ViewRun run = test::run_view(test::quoted(folder) + " --size " + std::to_string(w) + "x" +
                                               std::to_string(h) + " --screenshot " + test::quoted(png),
                                           png.string() + ".log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image<Rgba8> shot = read_png_rgba(png), preview = read_png_rgba(folder / "preview.png");
  ASSERT_EQ(shot.width, preview.width);
  ASSERT_EQ(shot.height, preview.height);
  // Lit pixels: facing the light and not shadowed (shading.h on the decoded maps).
  ASSERT_TRUE(scene.light);
  const glm::vec3 light = *scene.light;
  const float cell = 1.0f / float(w), aspect = float(h) / float(w);
  float top = 0.0f;
  for (float v : scene.relief.height.pixels) top = std::max(top, v);
  const auto height_at = [&](glm::vec2 xy) {
    return sample_bilinear(scene.relief.height, glm::vec2(xy.x / cell, (aspect - xy.y) / cell));
  };
  double sum = 0.0;
  size_t lit = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const glm::vec3 p((float(i) + 0.5f) * cell, aspect - (float(j) + 0.5f) * cell,
                        scene.relief.height(i, j));
      const glm::vec3 n =
          glm::normalize(glm::vec3(glm::vec3(scene.relief.normal(i, j))) / 255.0f * 2.0f - 1.0f);
      if (glm::dot(n, glm::normalize(light - p)) <= 0.0f ||
          light_visibility(height_at, p, light, top, cell, 256) == 0.0f)
        continue;
      const Rgba8 a = shot(i, j), b = preview(i, j);
      sum += (std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b)) / 3.0;
      ++lit;
    }
  ASSERT_GT(lit, size_t(w * h / 4));
  EXPECT_LT(sum / double(lit), 8.0) << "mean absolute difference on lit pixels, of 255";
}

TEST(GenerateFolder, ModelScreenshotMatchesOutlinePng) {
  RELIEVO_REQUIRE_XVFB();
  // The same camera (the canvas framing), hull widths, toon bands and light as the CPU outline render.
  const fs::path folder = sphere_folder();
  const fs::path png = folder.parent_path() / "model.png";
  const test::ViewRun run =
      test::run_view(test::quoted(folder) + " --mode model --size 160x160 --screenshot " + test::quoted(png),
                     png.string() + ".log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image<Rgba8> shot = read_png_rgba(png), outline = read_png_rgba(folder / "outline.png");
  ASSERT_EQ(shot.width, outline.width);
  ASSERT_EQ(shot.height, outline.height);
  double sum = 0.0;
  size_t differing = 0, dark = 0;
  for (size_t k = 0; k < shot.pixels.size(); ++k) {
    const Rgba8 a = shot.pixels[k], b = outline.pixels[k];
    sum += (std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b)) / 3.0;
    differing += a != b;
    dark += test::luma(b) < 60.0f;
  }
  EXPECT_GT(dark, 100u) << "the outline band is there to compare";
  EXPECT_LT(sum / double(shot.pixels.size()), 1.0);
  EXPECT_LT(differing, shot.pixels.size() / 100) << "rasterization may differ on a few edge pixels only";
}

TEST(GenerateFolder, ViewerPipelineReproducesTheBakedMaps) {
  const fs::path folder = sphere_folder();
  const view::Scene scene = view::load_scene(folder);
  ASSERT_TRUE(scene.has_parameters);
  ASSERT_TRUE(scene.has_model()) << "report.json names the model";
  view::JobProgress progress;
  const view::Scene regenerated = view::regenerate(scene.model, scene.parameters, progress);
  EXPECT_EQ(progress.fraction(), 1.0f);
  ASSERT_EQ(regenerated.relief.height.width, scene.relief.height.width);
  ASSERT_EQ(regenerated.relief.height.height, scene.relief.height.height);
  // Same parameters → the same maps as generate wrote, to the 16-bit step.
  float worst = 0.0f;
  for (size_t k = 0; k < scene.relief.height.pixels.size(); ++k)
    worst = std::max(worst, std::abs(regenerated.relief.height.pixels[k] - scene.relief.height.pixels[k]));
  float top = 0.0f;
  for (float v : scene.relief.height.pixels) top = std::max(top, v);
  EXPECT_LE(worst, top / 65535.0f * 1.01f);
  EXPECT_EQ(regenerated.relief.normal.pixels, scene.relief.normal.pixels);
  EXPECT_EQ(regenerated.relief.albedo.pixels, scene.relief.albedo.pixels);
  EXPECT_FALSE(regenerated.stroke_meshes.empty());
  EXPECT_FALSE(regenerated.strokes.empty());
  EXPECT_EQ(regenerated.canvas_size, glm::ivec2(160, 160));
}

TEST(GenerateFolder, EveryModeAndTheSideBySideLayoutRender) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path folder = sphere_folder();
  for (const std::string mode : {"model", "mesh", "strokes", "side-by-side"}) {
    const fs::path png = folder.parent_path() / (mode + ".png");
    const std::string args = mode == "side-by-side" ? "--side-by-side" : "--mode " + mode;
    const test::ViewRun run = test::run_view(
        test::quoted(folder) + " " + args + " --size 320x240 --screenshot " + test::quoted(png),
        png.string() + ".log");
    ASSERT_EQ(run.exit_code, 0) << mode << ": " << run.output;
    const Image<Rgba8> image = read_png_rgba(png);
    // Something besides the background: count pixels differing from the corner's colour.
    size_t content = 0;
    for (const Rgba8& c : image.pixels) content += c != image.pixels.front();
    EXPECT_GT(content, image.pixels.size() / 10) << mode;
  }
}

}  // namespace
}  // namespace relievo
