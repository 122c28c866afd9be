// relievo-view's line-art mode on real `relievo lineart` output folders and on a model, under xvfb-run:
// the drawing on screen is lineart.png; a scripted click moves a backbone seed and a scripted drag cuts a
// region, and the segments.json the viewer saves reads back through `relievo lineart --segments` — whose
// drawing is the one the viewer regenerated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/png.h"
#include "core/report.h"
#include "helpers.h"
#include "view/scene.h"
#include "viewer_run.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

const fs::path kTeapot = fs::path(RELIEVO_SOURCE_DIR) / "models" / "teapot.obj";

int run_lineart(const std::string& arguments, const fs::path& out) {
  const std::string command = std::string(RELIEVO_EXE) + " lineart " + test::quoted(kTeapot) + " -o " +
                              test::quoted(out) + " " + arguments + " -q > " +
                              test::quoted(out.string() + ".log") + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A lineart folder of the teapot at 256 pixels, one per test (CTest runs tests in parallel processes).
fs::path teapot_folder(const fs::path& dir) {
  EXPECT_EQ(run_lineart("--size 256", dir / "out"), 0) << "relievo lineart failed, see " << dir / "out.log";
  return dir / "out";
}

/// Share of pixels whose grey differs by more than 8 of 255, and the mean absolute difference.
std::pair<double, double> difference(const Image<Rgba8>& a, const Image<Rgba8>& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.pixels.size() != b.pixels.size()) return {1.0, 255.0};
  size_t differing = 0;
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const double d = std::abs(test::luma(a.pixels[i]) - test::luma(b.pixels[i]));
    sum += d;
    differing += d > 8.0;
  }
  return {double(differing) / double(a.pixels.size()), sum / double(a.pixels.size())};
}

/// The region with the most pixels.
size_t largest_region(const Segmentation& s) {
  size_t best = 0;
  for (size_t r = 1; r < s.regions.size(); ++r)
    if (s.regions[r].area > s.regions[best].area) best = r;
  return best;
}

glm::vec2 point_of(const nlohmann::json& value) {
  return {value[0].get<float>(), value[1].get<float>()};
}

std::string xy(glm::vec2 p) {
  return std::to_string(p.x) + "," + std::to_string(p.y);
}

TEST(LineartView, TheFolderShowsItsDrawing) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("lineart_view_drawing");
  const fs::path folder = teapot_folder(dir);
  const fs::path png = dir / "shot.png";
  // No --mode: a lineart folder opens in line-art mode.
  const test::ViewRun run =
      test::run_view(test::quoted(folder) + " --size 256x256 --no-segments --screenshot " + test::quoted(png),
                     dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto [differing, mean] = difference(read_png_rgba(png), read_png_rgba(folder / "lineart.png"));
  EXPECT_LT(differing, 0.001);
  EXPECT_LT(mean, 0.1);
  EXPECT_EQ(read_json(dir / "shot.json")["mode"], "lineart");

  // The LIC image under it and the boundaries over it change the picture, not the ink.
  const fs::path layers = dir / "layers.png";
  ASSERT_EQ(
      test::run_view(test::quoted(folder) + " --size 256x256 --lic --screenshot " + test::quoted(layers),
                     dir / "layers.log")
          .exit_code,
      0);
  EXPECT_GT(difference(read_png_rgba(layers), read_png_rgba(folder / "lineart.png")).first, 0.05);
}

TEST(LineartView, AClickMovesABackboneSeedThatReadsBack) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("lineart_view_click");
  const fs::path folder = teapot_folder(dir);
  const view::Scene scene = view::load_scene(folder);
  ASSERT_TRUE(scene.lineart && scene.has_model());
  const Segmentation& s = scene.lineart->segmentation;
  const size_t r = largest_region(s);
  // The pixel of the region farthest from its seed whose whole 7 × 7 neighbourhood is the region's.
  glm::vec2 target(-1.0f);
  float farthest = 0.0f;
  for (int y = 3; y + 3 < s.labels.height; ++y)
    for (int x = 3; x + 3 < s.labels.width; ++x) {
      bool inside = true;
      for (int dy = -3; dy <= 3 && inside; ++dy)
        for (int dx = -3; dx <= 3 && inside; ++dx) inside = s.labels(x + dx, y + dy) == int32_t(r);
      const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
      if (inside && glm::length(p - s.regions[r].backbone_seed) > farthest)
        target = p, farthest = glm::length(p - s.regions[r].backbone_seed);
    }
  ASSERT_GT(farthest, 10.0f);

  const fs::path saved = dir / "edited.json", png = dir / "edited.png";
  const test::ViewRun run = test::run_view(test::quoted(folder) +
                                               " --mode lineart --size 256x256 --no-segments "
                                               "--mouse click:" +
                                               xy(target) + " --save-segments " + test::quoted(saved) +
                                               " --screenshot " + test::quoted(png),
                                           dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json edited = read_json(saved), original = read_json(folder / "segments.json");
  ASSERT_EQ(edited["regions"].size(), original["regions"].size());
  const glm::vec2 seed = point_of(edited["regions"][r]["backbone_seed"]);
  EXPECT_NEAR(seed.x, target.x, 0.01f);
  EXPECT_NEAR(seed.y, target.y, 0.01f);

  // `relievo lineart --segments` takes the file, keeps the seed where it was clicked, and draws what the
  // viewer regenerated after the click.
  ASSERT_EQ(run_lineart("--size 256 --segments " + test::quoted(saved), dir / "again"), 0)
      << "see " << dir / "again.log";
  const glm::vec2 again = point_of(read_json(dir / "again" / "segments.json")["regions"][r]["backbone_seed"]);
  EXPECT_NEAR(again.x, target.x, 0.01f);
  EXPECT_NEAR(again.y, target.y, 0.01f);
  const auto [differing, mean] = difference(read_png_rgba(png), read_png_rgba(dir / "again" / "lineart.png"));
  EXPECT_LT(differing, 0.001);
  EXPECT_GT(difference(read_png_rgba(png), read_png_rgba(folder / "lineart.png")).first, 0.001)
      << "the new seed changed the drawing";
}

TEST(LineartView, ADragCutsARegionInTwo) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("lineart_view_drag");
  const fs::path folder = teapot_folder(dir);
  const view::Scene scene = view::load_scene(folder);
  ASSERT_TRUE(scene.lineart);
  const Segmentation& s = scene.lineart->segmentation;
  const size_t regions = s.regions.size();
  const int32_t r = int32_t(largest_region(s));
  // The longest run of the region along a row, crossed from a little before it to a little after.
  int row = 0, first = 0, last = -1;
  for (int y = 0; y < s.labels.height; ++y)
    for (int x = 0; x < s.labels.width; ++x) {
      if (s.labels(x, y) != r || (x > 0 && s.labels(x - 1, y) == r)) continue;
      int end = x;
      while (end + 1 < s.labels.width && s.labels(end + 1, y) == r) ++end;
      if (end - x > last - first) row = y, first = x, last = end;
    }
  ASSERT_GT(last - first, 40);
  std::string drag = "drag:";
  for (int x = std::max(first - 12, 1); x <= std::min(last + 12, 254); x += 6)
    drag += (drag.size() > 5 ? ";" : "") + xy({float(x), float(row) + 0.5f});

  const fs::path saved = dir / "cut-segments.json", png = dir / "cut.png";
  const test::ViewRun run =
      test::run_view(test::quoted(folder) + " --size 256x256 --mode lineart --mouse '" + drag +
                         "' --save-segments " + test::quoted(saved) + " --screenshot " + test::quoted(png),
                     dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(read_json(dir / "cut.json")["lineart"]["regions"], regions + 1) << "the frame-time JSON's count";
  const nlohmann::json cut = read_json(saved);
  ASSERT_EQ(cut["regions"].size(), regions + 1);
  // The pieces lie on either side of the stroke, each with its own seed.
  const float above = point_of(cut["regions"][size_t(r)]["backbone_seed"]).y - float(row),
              below = point_of(cut["regions"][size_t(r) + 1]["backbone_seed"]).y - float(row);
  EXPECT_LT(above * below, 0.0f);
  ASSERT_EQ(run_lineart("--size 256 --segments " + test::quoted(saved), dir / "again"), 0)
      << "see " << dir / "again.log";
  EXPECT_EQ(read_json(dir / "again" / "report.json")["counts"]["regions"], regions + 1);
}

TEST(LineartView, AModelOpensInLineartModeThroughTheCommandsPipeline) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("lineart_view_model");
  ASSERT_EQ(run_lineart("--size 512", dir / "out"), 0) << "see " << dir / "out.log";
  const fs::path png = dir / "shot.png";
  // The viewer's line-art canvas is 512 pixels wide, with the command's default camera and light.
  const test::ViewRun run =
      test::run_view(test::quoted(kTeapot) + " --mode lineart --size 512x512 --no-segments --screenshot " +
                         test::quoted(png),
                     dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto [differing, mean] = difference(read_png_rgba(png), read_png_rgba(dir / "out" / "lineart.png"));
  EXPECT_LT(differing, 0.001);
  EXPECT_LT(mean, 0.1);
}

}  // namespace
}  // namespace relievo
