// The target tone: more lights make it lighter, an environment map looked up by the normal shades the
// sphere as the map does (Fig. 5), the albedo darkens it, a constant is flat.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/png.h"
#include "penink/tone.h"
#include "penink_helpers.h"

namespace relievo {
namespace {

TEST(PeninkTone, MoreLightsGiveALighterTone) {
  const Mesh sphere = test::make_uv_sphere(1.0f, 24, 48);
  const CanvasResult canvas = test::penink_canvas(sphere, 128);
  const float d = glm::length(canvas.camera.eye - canvas.camera.target);
  ToneParams one;
  one.lights = {{d * glm::vec3(-0.5f, 0.7f, 0.2f), false}};
  ToneParams two = one;
  two.lights.push_back({glm::vec3(1.0f, -0.3f, 0.2f), true});
  const Image<float> a = target_tone(canvas.canvas, canvas.camera, one), b = target_tone(canvas.canvas, canvas.camera, two);
  size_t lighter = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    EXPECT_LE(b.pixels[i], a.pixels[i] + 1e-6f);
    lighter += b.pixels[i] < a.pixels[i] - 0.05f;
  }
  EXPECT_GT(lighter, 1000u);
}

TEST(PeninkTone, AnEnvironmentMapShadesByTheNormal) {
  // White sky over black ground.
  Image<Rgba8> sky(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) sky(x, y) = y < 16 ? Rgba8(255, 255, 255, 255) : Rgba8(0, 0, 0, 255);
  const std::filesystem::path path = test::output_dir("penink_tone_environment") / "sky.png";
  write_png(path, sky);
  const Mesh sphere = test::make_uv_sphere(1.0f, 24, 48);
  const CanvasResult canvas = test::penink_canvas(sphere, 128, 0.0f);
  ToneParams params;
  params.environment = read_environment(path);
  params.environment_weight = 1.0f;
  params.texture = false;
  const Image<float> tone = target_tone(canvas.canvas, canvas.camera, params);
  EXPECT_LT(tone(64, 20), 0.05f);   // the normal points up: white sky
  EXPECT_GT(tone(64, 108), 0.95f);  // down: black ground
  EXPECT_THROW(read_environment(path.parent_path() / "missing.png"), Error);
}

TEST(PeninkTone, AlbedoDarkensAndAConstantIsFlat) {
  const Mesh sphere = test::make_uv_sphere(1.0f, 24, 48);
  const CanvasResult canvas = test::penink_canvas(sphere, 128);
  ToneParams lit, white;
  white.texture = false;
  const Image<float> a = target_tone(canvas.canvas, canvas.camera, lit), b = target_tone(canvas.canvas, canvas.camera, white);
  EXPECT_GT(a(64, 64), b(64, 64));
  ToneParams flat;
  flat.constant = 0.3f;
  const Image<float> c = target_tone(canvas.canvas, canvas.camera, flat);
  EXPECT_FLOAT_EQ(c(64, 64), 0.3f);
  EXPECT_FLOAT_EQ(c(0, 0), 0.0f);  // background
}

}  // namespace
}  // namespace relievo
