// `relievo sketch`: its products from a photograph and from a model, the SVG through a real renderer,
// the same bytes for the same seed at any thread count, and bad input or options refused with nothing
// written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/file_io.h"
#include "core/png.h"
#include "helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

const std::string kCoffee = std::string(RELIEVO_SOURCE_DIR) + "/models/photos/coffee.jpg";
const std::string kSpot = std::string(RELIEVO_SOURCE_DIR) + "/models/spot-textured/spot_painted.obj";

test::ProgramRun sketch(const std::string& input, const fs::path& out,
                        const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"sketch", input, "-o", out.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_program(RELIEVO_BINARY, args);
}

nlohmann::json report_of(const fs::path& dir) {
  const std::vector<uint8_t> bytes = read_file(dir / "report.json");
  return nlohmann::json::parse(bytes.begin(), bytes.end());
}

TEST(SketchCommand, DrawsAPhotographWithItsProducts) {
  const fs::path dir = test::output_dir("sketch_command_photo");
  const test::ProgramRun run = sketch(kCoffee, dir, {"--svg", "--size", "300"});
  ASSERT_EQ(run.code, 0) << run.err;
  const Image<Rgba8> picture = read_png_rgba(dir / "sketch.png");
  EXPECT_EQ(picture.width, 300);
  EXPECT_EQ(picture.height, 200);  // the photograph's 3:2
  EXPECT_EQ(read_png_rgba(dir / "direction.png").width, 300);
  const nlohmann::json report = report_of(dir);
  EXPECT_GT(report["counts"]["strokes"].get<int>(), 500);
  EXPECT_GT(report["counts"]["representatives"].get<int>(), 100);
  EXPECT_EQ(report["parameters"]["pencil"], "HB");
  EXPECT_TRUE(report["timings_ms"].contains("feature_lines"));
  // strokes.svg renders with a real SVG renderer.
  const fs::path png = dir / "svg.png";
  const test::ProgramRun svg =
      test::run_program_line("rsvg-convert", "-w 300 -h 200 -b white -o " + test::shell_quoted(png.string()) +
                                                 " " + test::shell_quoted((dir / "strokes.svg").string()));
  ASSERT_EQ(svg.code, 0) << svg.err;
  const Image<Rgba8> rendered = read_png_rgba(png);
  size_t dark = 0;
  for (const Rgba8& p : rendered.pixels) dark += p.r < 200;
  EXPECT_GT(dark, rendered.pixels.size() / 10);
}

TEST(SketchCommand, TheSameSeedGivesTheSameBytesAtAnyThreadCount) {
  const fs::path base = test::output_dir("sketch_command_seed");
  const auto run_with = [&](const std::string& name, const std::string& threads, const std::string& seed) {
    const fs::path dir = base / name;
    const test::ProgramRun run = test::run_program_line(
        "env", "RELIEVO_THREADS=" + threads + " " + test::shell_quoted(RELIEVO_BINARY) + " sketch " +
                   test::shell_quoted(kCoffee) + " -o " + test::shell_quoted(dir.string()) +
                   " --size 240 --svg --quiet --seed " + seed);
    EXPECT_EQ(run.code, 0) << run.err;
    return dir;
  };
  const fs::path one = run_with("one", "1", "5"), two = run_with("two", "2", "5"),
                 other = run_with("other", "2", "6");
  for (const char* name : {"sketch.png", "direction.png", "strokes.svg"})
    EXPECT_EQ(read_file(one / name), read_file(two / name)) << name;
  EXPECT_NE(read_file(one / "sketch.png"), read_file(other / "sketch.png"));
}

TEST(SketchCommand, DrawsAModelThroughItsCanvas) {
  const fs::path dir = test::output_dir("sketch_command_model");
  const test::ProgramRun run = sketch(kSpot, dir, {"--size", "256", "--yaw", "150"});
  ASSERT_EQ(run.code, 0) << run.err;
  const Image<Rgba8> picture = read_png_rgba(dir / "sketch.png");
  ASSERT_EQ(picture.width, 256);
  EXPECT_GT(picture(0, 0).r, 230);  // paper in the corners, off the model
  EXPECT_GT(picture(255, 255).r, 230);
  size_t dark = 0;
  for (const Rgba8& p : picture.pixels) dark += p.r < 128;
  EXPECT_GT(dark, 500u);
  const nlohmann::json report = report_of(dir);
  EXPECT_EQ(report["source"]["kind"], "model");
  // The detail layer (the red paint) selects harder pencils than the default HB in places.
  size_t harder = 0;
  for (auto& [name, count] : report["counts"]["strokes_per_pencil"].items())
    if (name.find('H') != std::string::npos && name != "HB") harder += count.get<size_t>();
  EXPECT_GT(harder, 0u);
}

void expect_refused(const std::string& input, const std::vector<std::string>& extra, int code) {
  const fs::path dir = test::output_dir(std::string("sketch_command_refused_") +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name()) /
                       "out";
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  const test::ProgramRun run = sketch(input, dir, extra);
  EXPECT_EQ(run.code, code) << input << " " << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(dir)) << input;
  for (const auto& entry : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".out.tmp"), std::string::npos) << entry.path();
}

TEST(SketchCommand, BadPicturesExitTwoAndWriteNothing) {
  const fs::path dir = test::output_dir("sketch_command_bad");
  fs::create_directories(dir);
  expect_refused((dir / "missing.png").string(), {}, 2);
  const std::vector<uint8_t> jpeg = read_file(kCoffee);  // truncated inside its header
  std::ofstream(dir / "truncated.jpg", std::ios::binary)
      .write(reinterpret_cast<const char*>(jpeg.data()), 300);
  expect_refused((dir / "truncated.jpg").string(), {}, 2);
  write_png(dir / "one.png", Image<uint8_t>(1, 1, 128));
  std::vector<uint8_t> png = read_file(dir / "one.png");
  for (int i = 16; i < 24; ++i) png[size_t(i)] = 0;  // IHDR width and height 0
  std::ofstream(dir / "empty.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  expect_refused((dir / "empty.png").string(), {}, 2);
  std::ofstream(dir / "zero.png");  // zero bytes
  expect_refused((dir / "zero.png").string(), {}, 2);
}

TEST(SketchCommand, OptionsOutOfRangeAreUsageErrors) {
  expect_refused(kCoffee, {"--cell", "40"}, 1);
  expect_refused(kCoffee, {"--contrast", "0.3,-0.3"}, 1);
  expect_refused(kCoffee, {"--contrast", "0.5,0"}, 1);
  expect_refused(kCoffee, {"--pencil", "10B"}, 1);
  expect_refused(kCoffee, {"--epsilon", "nan"}, 1);
  expect_refused(kCoffee, {"--size", "8"}, 1);
  expect_refused(kCoffee, {"--yaw", "30"}, 1);
  expect_refused(kCoffee, {"--length", "1.5,0.5"}, 1);
}

const std::string kAstronaut = std::string(RELIEVO_SOURCE_DIR) + "/models/photos/astronaut.jpg";

// The darkness (1 − grey) of a sketch averaged over a box of pixels.
double mean_darkness(const Image<Rgba8>& picture, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) sum += 1.0 - picture(x, y).r / 255.0;
  return sum / double((x1 - x0) * (y1 - y0));
}

// The portrait template places its regions (reported with their pencils), and a regions file drawing the
// left half with a hard pencil and few strokes lightens it against the same sketch without regions.
TEST(SketchCommand, PortraitAndRegionsFilesSetTheirOwnPencils) {
  const fs::path base = test::output_dir("sketch_command_regions");
  fs::remove_all(base);
  const test::ProgramRun portrait = sketch(kAstronaut, base / "portrait", {"--portrait", "224,127,225,91", "--size", "256"});
  ASSERT_EQ(portrait.code, 0) << portrait.err;
  const nlohmann::json names = report_of(base / "portrait")["regions"];
  ASSERT_EQ(names.size(), 9u);
  bool hair = false;
  for (const auto& name : names) hair |= name.get<std::string>().rfind("hair", 0) == 0;
  EXPECT_TRUE(hair) << names;

  fs::create_directories(base);
  std::ofstream(base / "left.json")
      << R"({"regions": [{"name": "left", "polygon": [[0, 0], [300, 0], [300, 400], [0, 400]], "pencil": "6H", "density": 0.2}]})";
  ASSERT_EQ(sketch(kCoffee, base / "plain", {"--size", "300"}).code, 0);
  const test::ProgramRun regions = sketch(kCoffee, base / "left", {"--size", "300", "--regions", (base / "left.json").string()});
  ASSERT_EQ(regions.code, 0) << regions.err;
  const Image<Rgba8> plain = read_png_rgba(base / "plain" / "sketch.png");
  const Image<Rgba8> left = read_png_rgba(base / "left" / "sketch.png");
  // The region covers x < 300 of the 600-pixel photograph: x < 150 of the 300-pixel sketch.
  EXPECT_LT(mean_darkness(left, 0, 0, 140, 200), 0.8 * mean_darkness(plain, 0, 0, 140, 200));
  EXPECT_NEAR(mean_darkness(left, 160, 0, 300, 200), mean_darkness(plain, 160, 0, 300, 200), 0.02);
  // A region outside the picture, a malformed file and a portrait off the picture are refused.
  std::ofstream(base / "outside.json") << R"({"regions": [{"polygon": [[700, 0], [800, 0], [800, 50]]}]})";
  std::ofstream(base / "malformed.json") << R"({"regions": [{"polygon": )";
  expect_refused(kCoffee, {"--regions", (base / "outside.json").string()}, 2);
  expect_refused(kCoffee, {"--regions", (base / "malformed.json").string()}, 2);
  expect_refused(kAstronaut, {"--portrait", "900,127,225,91"}, 1);
}

}  // namespace
}  // namespace relievo
