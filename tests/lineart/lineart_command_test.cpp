// `relievo lineart`: its products, the SVG against the PNG through a real SVG renderer, and that bad
// input exits 2 with one line and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/file_io.h"
#include "core/png.h"
#include "core/report.h"
#include "helpers.h"
#include "mesh/save.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

const std::string kTeapot = std::string(RELIEVO_SOURCE_DIR) + "/models/teapot.obj";

test::ProgramRun lineart(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"lineart", kTeapot, "-o", out.string(), "--size", "256", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_program(RELIEVO_BINARY, args);
}

double mean_difference(const Image<Rgba8>& a, const Image<Rgba8>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    sum += std::abs(double(a.pixels[i].r) - double(b.pixels[i].r)) / 255.0;
  return sum / double(a.pixels.size());
}

TEST(LineartCommand, WritesItsProductsAndTheSvgRendersLikeThePng) {
  const fs::path dir = test::output_dir("lineart_command") / "out";
  const test::ProgramRun run = lineart(dir);
  ASSERT_EQ(run.code, 0) << run.err;
  for (const char* name : {"lineart.svg", "lineart.png", "segments.json", "segments.png", "report.json"})
    EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
  const std::vector<uint8_t> bytes = read_file(dir / "report.json");
  const nlohmann::json report = nlohmann::json::parse(bytes.begin(), bytes.end());
  EXPECT_GT(report["counts"]["hatches"].get<int>(), 20);
  EXPECT_GT(report["counts"]["ink_length_px"]["total"].get<double>(), 1000.0);
  EXPECT_TRUE(report["timings_ms"].contains("fishbones"));

  if (std::system("command -v rsvg-convert > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "rsvg-convert is not installed";
  const fs::path rendered = dir.parent_path() / "rsvg.png";
  const std::string command = "rsvg-convert -w 256 -h 256 -b white -o " +
                              test::shell_quoted(rendered.string()) + " " +
                              test::shell_quoted((dir / "lineart.svg").string());
  ASSERT_EQ(std::system(command.c_str()), 0);
  const Image<Rgba8> ours = read_png_rgba(dir / "lineart.png"), theirs = read_png_rgba(rendered);
  ASSERT_EQ(ours.width, theirs.width);
  ASSERT_EQ(ours.height, theirs.height);
  EXPECT_LT(mean_difference(ours, theirs), 0.01);
}

TEST(LineartCommand, PlotterOutputIsPenPathsInAShorterOrder) {
  const fs::path dir = test::output_dir("lineart_command_plotter") / "out";
  const test::ProgramRun run = lineart(dir, {"--plotter", "0.3"});
  ASSERT_EQ(run.code, 0) << run.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "plotter.svg"));
  const std::vector<uint8_t> bytes = read_file(dir / "report.json");
  const nlohmann::json plotter = nlohmann::json::parse(bytes.begin(), bytes.end())["plotter"];
  EXPECT_GT(plotter["paths"].get<int>(), 20);
  EXPECT_LT(plotter["pen_up_mm_after"].get<double>(), plotter["pen_up_mm_before"].get<double>());
  if (std::system("command -v rsvg-convert > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "rsvg-convert is not installed";
  const std::string command = "rsvg-convert -w 256 -h 256 -b white -o " +
                              test::shell_quoted((dir.parent_path() / "plotter.png").string()) + " " +
                              test::shell_quoted((dir / "plotter.svg").string());
  EXPECT_EQ(std::system(command.c_str()), 0);
}

TEST(LineartCommand, AnUneditedSegmentsFileGivesTheSameRegions) {
  const fs::path base = test::output_dir("lineart_command_segments");
  ASSERT_EQ(lineart(base / "first").code, 0);
  const test::ProgramRun again =
      lineart(base / "second", {"--segments", (base / "first" / "segments.json").string()});
  ASSERT_EQ(again.code, 0) << again.err;
  const auto regions = [](const fs::path& report) {
    const std::vector<uint8_t> bytes = read_file(report);
    return nlohmann::json::parse(bytes.begin(), bytes.end())["counts"]["regions"].get<int>();
  };
  EXPECT_EQ(regions(base / "second" / "report.json"), regions(base / "first" / "report.json"));
}

void expect_refused(const test::ProgramRun& run, const fs::path& out) {
  EXPECT_EQ(run.code, 2) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(out));
  for (const fs::directory_entry& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".out.tmp"), std::string::npos) << e.path();
}

TEST(LineartCommand, BadSegmentsExitTwoAndWriteNothing) {
  const fs::path base = test::output_dir("lineart_command_bad");
  ASSERT_EQ(lineart(base / "first").code, 0);
  std::ofstream(base / "garbled.json") << "{\"width\": 256, \"regions\": [ {";
  expect_refused(lineart(base / "out", {"--segments", (base / "garbled.json").string()}), base / "out");

  const std::vector<uint8_t> bytes = read_file(base / "first" / "segments.json");
  nlohmann::json doc = nlohmann::json::parse(bytes.begin(), bytes.end());
  doc["regions"][0]["backbone_seed"] = nlohmann::json::array({0.5, 0.5});
  write_json(base / "outside.json", doc);
  expect_refused(lineart(base / "out", {"--segments", (base / "outside.json").string()}), base / "out");
  expect_refused(lineart(base / "out", {"--segments", (base / "missing.json").string()}), base / "out");
}

TEST(LineartCommand, OptionsOutsideTheirRangesAreUsageErrors) {
  const fs::path base = test::output_dir("lineart_command_usage");
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--spacing", "0.5"},
                                             {"--c-min", "nan"},
                                             {"--width-mm", "0"},
                                             {"--c-min", "0.8", "--c-max", "0.5"}}) {
    const test::ProgramRun run = lineart(base / "out", bad);
    EXPECT_EQ(run.code, 1) << bad[0] << ": " << run.err;
    EXPECT_FALSE(fs::exists(base / "out"));
  }
}

}  // namespace
}  // namespace relievo
