// relievo-view in model mode (inverted hull) and its command line, under xvfb-run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/png.h"
#include "core/report.h"
#include "helpers.h"
#include "viewer_run.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

/// Width in pixels of the dark band met walking along row y from x0 in direction dx, past the background.
int band_width(const Image<Rgba8>& image, int y, int x0, int dx) {
  int x = x0;
  while (x >= 0 && x < image.width && test::luma(image(x, y)) > 200.0f) x += dx;  // background
  int width = 0;
  while (x >= 0 && x < image.width && test::luma(image(x, y)) < 60.0f) {  // outline
    ++width;
    x += dx;
  }
  return width;
}

TEST(ModelScreenshot, OutlineIsWiderOnTheRedHalf) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("model_half_red");
  test::write_ply(dir / "half_red_sphere.ply", test::make_sphere(1.0f, 48, 96, true));
  const fs::path png = dir / "outline.png";
  const test::ViewRun run = test::run_view(test::quoted(dir / "half_red_sphere.ply") +
                                               " --mode model --size 400x400 --yaw 0 --pitch 0 --light 0,0,1 "
                                               "--shading lambert --screenshot " +
                                               test::quoted(png),
                                           dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image<Rgba8> image = read_png_rgba(png);
  // Red (t_max) is on +x, the right of the screen from the front; no red (t_min) on the left.
  int left = 0, right = 0;
  for (int y = 180; y <= 220; y += 10) {
    left += band_width(image, y, 0, +1);
    right += band_width(image, y, image.width - 1, -1);
  }
  EXPECT_GT(right, left + 5 * 2) << "left " << left << " px, right " << right << " px over 5 rows";
  EXPECT_GE(right, 5 * 2) << "the red half's band is at least 2 px wide";
}

TEST(ModelScreenshot, VertexColourViewShowsThePaint) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("model_vertex_colours");
  test::write_ply(dir / "sphere.ply", test::make_sphere(1.0f, 32, 64, true));
  const fs::path png = dir / "colours.png";
  const test::ViewRun run =
      test::run_view(test::quoted(dir / "sphere.ply") +
                         " --mode model --size 300x300 --yaw 0 --pitch 0 --shading colors "
                         "--screenshot " +
                         test::quoted(png),
                     dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image<Rgba8> image = read_png_rgba(png);
  // RGB(1, 1 - r, 1 - r): red where r = 1 (right), white where r = 0 (left).
  const Rgba8 right = image(200, 150), left = image(100, 150);
  EXPECT_EQ(right.r, 255);
  EXPECT_LT(right.g, 10);
  EXPECT_EQ(left, Rgba8(255, 255, 255, 255));
}

TEST(ViewerCommandLine, FramesWriteTheFrameTimes) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("viewer_frames");
  test::write_ply(dir / "cube.ply", test::make_cube());
  const fs::path png = dir / "cube.png";
  const test::ViewRun run = test::run_view(
      test::quoted(dir / "cube.ply") + " --size 160x120 --frames 6 --screenshot " + test::quoted(png),
      dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json stats = read_json(dir / "cube.json");
  EXPECT_EQ(stats["frames"], 6);
  EXPECT_EQ(stats["mode"], "model");
  EXPECT_GT(stats["frame_ms"]["median"].get<double>(), 0.0);
  EXPECT_EQ(stats["size"][0], 160);
  EXPECT_EQ(read_png_rgba(png).width, 160);
}

TEST(ViewerCommandLine, ShaderErrorsNameTheFileAndLine) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("viewer_shader_error");
  const fs::path shaders = dir / "shaders";
  fs::copy(fs::path(RELIEVO_SOURCE_DIR) / "shaders", shaders);
  // Break the included lighting code: the message must point into lighting.glsl, not the expanded text.
  std::ofstream(shaders / "lighting.glsl", std::ios::app) << "float broken() { return undeclared_name; }\n";
  test::write_ply(dir / "cube.ply", test::make_cube());
  const test::ViewRun run =
      test::run_view("--screenshot " + test::quoted(dir / "x.png") + " " + test::quoted(dir / "cube.ply"),
                     dir / "run.log", std::string("RELIEVO_SHADER_DIR=") + test::quoted(shaders));
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("does not compile"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("lighting.glsl:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("undeclared_name"), std::string::npos) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(ViewerCommandLine, ShaderDirectoryOverride) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("viewer_shader_dir");
  fs::copy(fs::path(RELIEVO_SOURCE_DIR) / "shaders", dir / "shaders");
  test::write_ply(dir / "cube.ply", test::make_cube());
  const test::ViewRun run = test::run_view(
      test::quoted(dir / "cube.ply") + " --size 64x64 --screenshot " + test::quoted(dir / "x.png"),
      dir / "run.log", std::string("RELIEVO_SHADER_DIR=") + test::quoted(dir / "shaders"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(read_json(dir / "x.json")["shaders"], (dir / "shaders").string());
}

TEST(ViewerCommandLine, HeadlessNeedsNoDisplayAndDrawsTheSamePicture) {
  const fs::path dir = test::output_dir("viewer_headless");
  test::write_ply(dir / "sphere.ply", test::make_sphere(1.0f, 32, 64, true));
  const std::string args = test::quoted(dir / "sphere.ply") + " --mode model --size 200x150 --screenshot ";
  // No X display at all: EGL surfaceless.
  const std::string command = "env -u DISPLAY " + std::string(RELIEVO_VIEW_EXE) + " " + args +
                              test::quoted(dir / "headless.png") + " --headless > " +
                              test::quoted(dir / "run.log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << dir / "run.log";
  EXPECT_EQ(read_png_rgba(dir / "headless.png").width, 200);
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed: no windowed picture to compare";
  const test::ViewRun run = test::run_view(args + test::quoted(dir / "window.png"), dir / "window.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(read_png_rgba(dir / "headless.png").pixels, read_png_rgba(dir / "window.png").pixels);
}

TEST(ViewerCommandLine, ErrorsAreOneLineWithTheExitCodesOfRelievo) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("viewer_errors");
  const fs::path png = dir / "never.png";
  struct Case {
    std::string arguments;
    int exit_code;
  };
  test::write_ply(dir / "cube.ply", test::make_cube());
  std::ofstream(dir / "garbled.ply") << "ply\nformat ascii 1.0\nelement vertex banana\n";
  const Case cases[] = {
      {test::quoted(dir / "missing.obj"), 2},
      {test::quoted(dir / "garbled.ply"), 2},
      {test::quoted(dir) + "", 2},  // a folder that is not a generate output
      {test::quoted(dir / "cube.ply") + " --mode sideways", 1},
      {test::quoted(dir / "cube.ply") + " --size 12x12", 1},
      {test::quoted(dir / "cube.ply") + " --light 1", 1},
      {test::quoted(dir / "cube.ply") + " --frames 0", 1},
      {test::quoted(dir / "cube.ply") + " --headless --panel", 1},
      {test::quoted(dir / "cube.ply") + " --brush paint --paint 1,1", 1},
      {test::quoted(dir / "cube.ply") + " --mouse click:1,1", 1},  // gestures are line art's
      {test::quoted(dir / "cube.ply") + " --mode lineart --mouse tap:1,1", 1},
      {"", 1},
  };
  for (const Case& c : cases) {
    const test::ViewRun run =
        test::run_view(c.arguments + " --screenshot " + test::quoted(png), dir / "run.log");
    EXPECT_EQ(run.exit_code, c.exit_code) << c.arguments << ": " << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << c.arguments << ": " << run.output;
    EXPECT_EQ(run.output.rfind("relievo-view: error: ", 0), 0u) << run.output;
    EXPECT_FALSE(fs::exists(png)) << c.arguments;
  }
}

}  // namespace
}  // namespace relievo
