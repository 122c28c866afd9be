// `relievo palette` and `relievo generate --palette` on the command line: charts from images and keywords,
// determinism with --seed, and bad input (unreadable images, malformed charts) exiting 2 with one line on
// stderr and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/png.h"
#include "core/rng.h"
#include "helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

test::ProgramRun relievo(const std::vector<std::string>& arguments) {
  return test::run_program(RELIEVO_BINARY, arguments);
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t lines(const std::string& text) {
  return size_t(std::count(text.begin(), text.end(), '\n'));
}

// Random blocks of colour: enough distinct colours that the k-means start matters.
fs::path noise_png(const fs::path& dir, const std::string& name, uint64_t seed) {
  Image<Rgb8> image(48, 48);
  Rng rng(seed);
  for (int by = 0; by < 48; by += 8)
    for (int bx = 0; bx < 48; bx += 8) {
      const Rgb8 c(uint8_t(rng.below(256)), uint8_t(rng.below(256)), uint8_t(rng.below(256)));
      for (int y = by; y < by + 8; ++y)
        for (int x = bx; x < bx + 8; ++x) image(x, y) = c;
    }
  write_png(dir / name, image);
  return dir / name;
}

const std::string kSpot = std::string(RELIEVO_SOURCE_DIR) + "/models/spot.ply";

TEST(PaletteCli, ChartsFromImagesAreDeterministicWithTheSeed) {
  const fs::path dir = test::output_dir("palette_cli_seed");
  const fs::path images = dir / "images";
  fs::create_directories(images);
  for (int k = 0; k < 3; ++k) noise_png(images, "noise" + std::to_string(k) + ".png", uint64_t(k + 1));
  ASSERT_EQ(relievo({"palette", "--images", images.string(), "-o", (dir / "a.json").string(), "--colours",
                     "5", "--seed", "4", "--quiet"})
                .code,
            0);
  ASSERT_EQ(relievo({"palette", "--images", images.string(), "-o", (dir / "b.json").string(), "--colours",
                     "5", "--seed", "4", "--quiet"})
                .code,
            0);
  ASSERT_EQ(relievo({"palette", "--images", images.string(), "-o", (dir / "c.json").string(), "--colours",
                     "5", "--seed", "5", "--quiet"})
                .code,
            0);
  EXPECT_EQ(text_of(dir / "a.json"), text_of(dir / "b.json"));
  EXPECT_NE(text_of(dir / "a.json"), text_of(dir / "c.json"));
  const nlohmann::json chart = nlohmann::json::parse(text_of(dir / "a.json"));
  EXPECT_EQ(chart["version"], 1);
  EXPECT_EQ(chart["colors"].size(), 5u);
}

TEST(PaletteCli, KeywordListAndSwatch) {
  const fs::path dir = test::output_dir("palette_cli_keyword");
  const test::ProgramRun listed = relievo({"palette", "--list"});
  EXPECT_EQ(listed.code, 0);
  EXPECT_NE(listed.out.find("vermeer"), std::string::npos);
  EXPECT_GE(lines(listed.out), 8u);
  const test::ProgramRun made = relievo({"palette", "--keyword", "vangogh", "--mood", "energetic:0.5", "-o",
                                         (dir / "vg.json").string(), "--swatch", (dir / "vg.png").string()});
  ASSERT_EQ(made.code, 0) << made.err;
  const Image<Rgba8> swatch = read_png_rgba(dir / "vg.png");
  EXPECT_EQ(swatch.width, 640);
  const nlohmann::json chart = nlohmann::json::parse(text_of(dir / "vg.json"));
  EXPECT_EQ(chart["name"], "vangogh");
  EXPECT_NE(chart["source"].get<std::string>().find("energetic +0.50"), std::string::npos);
}

TEST(PaletteCli, UnreadableImagesExit2WithNothingWritten) {
  const fs::path dir = test::output_dir("palette_cli_bad_images");
  std::ofstream(dir / "broken.png") << "\x89PNG but not really";
  const fs::path good = noise_png(dir, "good.png", 1);
  for (const std::vector<std::string>& inputs : {std::vector<std::string>{(dir / "broken.png").string()},
                                                 {good.string(), (dir / "missing.png").string()},
                                                 {(dir / "empty-folder").string()}}) {
    if (inputs[0].find("empty-folder") != std::string::npos) fs::create_directories(inputs[0]);
    std::vector<std::string> arguments = {"palette", "--images"};
    arguments.insert(arguments.end(), inputs.begin(), inputs.end());
    for (const char* a : {"-o", "chart.json"}) arguments.push_back(a);
    arguments.back() = (dir / "chart.json").string();
    const test::ProgramRun run = relievo(arguments);
    EXPECT_EQ(run.code, 2) << inputs[0];
    EXPECT_EQ(lines(run.err), 1u) << run.err;
    EXPECT_FALSE(fs::exists(dir / "chart.json"));
  }
  EXPECT_EQ(relievo({"palette", "--keyword", "picasso", "-o", (dir / "chart.json").string()}).code, 2);
  EXPECT_FALSE(fs::exists(dir / "chart.json"));
  EXPECT_EQ(relievo({"palette", "--keyword", "monet"}).code, 1) << "no -o";
  EXPECT_EQ(relievo({"palette", "--keyword", "monet", "--images", good.string(), "-o", "x.json"}).code, 1);
  EXPECT_EQ(relievo({"palette", "--images", good.string(), "--colours", "0", "-o", "x.json"}).code, 1);
}

TEST(PaletteCli, MalformedChartsExit2BeforeGenerateWritesAnything) {
  const fs::path dir = test::output_dir("palette_cli_bad_chart");
  std::ofstream(dir / "garbled.json") << "{\"version\": 1, \"colors\": [";
  std::ofstream(dir / "wrong.json") << R"({"version": 1, "colors": [{"srgb": "#12345"}]})";
  std::ofstream(dir / "config.json") << R"({"palette": {"chart": ")" + (dir / "wrong.json").string() +
                                            R"("}})";
  const std::vector<std::vector<std::string>> cases = {{"--palette", (dir / "garbled.json").string()},
                                                       {"--palette", (dir / "wrong.json").string()},
                                                       {"--palette", (dir / "missing.json").string()},
                                                       {"--config", (dir / "config.json").string()}};
  for (const std::vector<std::string>& extra : cases) {
    std::vector<std::string> arguments = {"generate", kSpot, "-o", (dir / "out").string(), "--size", "64"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const test::ProgramRun run = relievo(arguments);
    EXPECT_EQ(run.code, 2) << extra[1];
    EXPECT_EQ(lines(run.err), 1u) << run.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << extra[1];
  }
  EXPECT_EQ(relievo({"generate", kSpot, "-o", (dir / "out").string(), "--mood", "joyful:0.3"}).code, 1);
  EXPECT_EQ(relievo({"generate", kSpot, "-o", (dir / "out").string(), "--palette-blend", "1.5"}).code, 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(PaletteCli, GenerateRecordsTheChartInTheReport) {
  const fs::path dir = test::output_dir("palette_cli_generate");
  const test::ProgramRun run = relievo({"generate", kSpot, "-o", (dir / "out").string(), "--size", "96",
                                        "--yaw", "150", "--palette", "autumn", "--mood", "depressed:0.4",
                                        "--mood", "warm:0.2", "--palette-blend", "0.1", "--quiet"});
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(text_of(dir / "out" / "report.json"));
  ASSERT_TRUE(report.contains("palette"));
  EXPECT_EQ(report["palette"]["chart"], "autumn");
  EXPECT_FLOAT_EQ(report["palette"]["mood"]["energetic"].get<float>(), -0.4f);
  EXPECT_FLOAT_EQ(report["palette"]["mood"]["warm"].get<float>(), 0.2f);
  EXPECT_EQ(report["palette"]["colors"].size(), 8u);
  EXPECT_EQ(report["parameters"]["palette"]["chart"], "autumn");
  EXPECT_FLOAT_EQ(report["parameters"]["palette"]["blend"].get<float>(), 0.1f);
  const test::ProgramRun ranges = relievo({"styles", "--ranges"});
  const nlohmann::json r = nlohmann::json::parse(ranges.out);
  EXPECT_EQ(r["palette"]["blend"], nlohmann::json::array({0.0, 1.0}));
  EXPECT_EQ(r["palette"]["mood"]["energetic"], nlohmann::json::array({-1.0, 1.0}));
}

}  // namespace
}  // namespace relievo
