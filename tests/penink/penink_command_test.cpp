// `relievo penink` as a program: its products, the SVG against the PNG through a real SVG renderer
// (rsvg-convert), the same bytes for the same seed, and that malformed options exit 1 and bad input
// exits 2, each with one line and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/png.h"
#include "penink_helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

// The UV sphere as an OBJ file, written once per test process (each test runs as a process of its own,
// so each writes its own copy).
const fs::path& sphere_obj() {
  static const fs::path path = [] {
    const fs::path p = test::output_dir(std::string("penink_command_model_") +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name()) /
                       "sphere.obj";
    test::write_uv_obj(test::make_uv_sphere(), p);
    return p;
  }();
  return path;
}

test::ProgramRun penink(const fs::path& out, const std::vector<std::string>& extra = {},
                        const std::string& model = sphere_obj().string()) {
  std::vector<std::string> args = {"penink", model, "-o", out.string(), "--size", "256", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_program(RELIEVO_BINARY, args);
}

nlohmann::json read_json(const fs::path& path) {
  const std::vector<uint8_t> bytes = read_file(path);
  return nlohmann::json::parse(bytes.begin(), bytes.end());
}

// Mean and largest absolute difference of the 4×4-pixel block means of two grey pictures: the same shapes
// give the same ink per block whatever each renderer's anti-aliasing of hairlines.
std::pair<double, double> block_difference(const Image<Rgba8>& a, const Image<Rgba8>& b) {
  double sum = 0.0, largest = 0.0;
  size_t blocks = 0;
  for (int y0 = 0; y0 + 4 <= a.height; y0 += 4)
    for (int x0 = 0; x0 + 4 <= a.width; x0 += 4) {
      double d = 0.0;
      for (int y = y0; y < y0 + 4; ++y)
        for (int x = x0; x < x0 + 4; ++x) d += (double(a(x, y).r) - double(b(x, y).r)) / (255.0 * 16.0);
      sum += std::abs(d);
      largest = std::max(largest, std::abs(d));
      ++blocks;
    }
  return {sum / double(blocks), largest};
}

void expect_svg_renders_like_png(const fs::path& dir) {
  if (std::system("command -v rsvg-convert > /dev/null 2>&1") != 0) GTEST_SKIP() << "rsvg-convert is not installed";
  const fs::path rendered = dir.parent_path() / (dir.filename().string() + "-rsvg.png");
  const std::string command = "rsvg-convert -w 256 -h 256 -b white -o " + test::shell_quoted(rendered.string()) +
                              " " + test::shell_quoted((dir / "penink.svg").string());
  ASSERT_EQ(std::system(command.c_str()), 0);
  const Image<Rgba8> ours = read_png_rgba(dir / "penink.png"), theirs = read_png_rgba(rendered);
  ASSERT_EQ(ours.width, theirs.width);
  ASSERT_EQ(ours.height, theirs.height);
  const auto [mean, largest] = block_difference(ours, theirs);
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(largest, 0.15);
}

TEST(PeninkCommand, WritesItsProductsAndEachSvgRendersLikeThePng) {
  const fs::path base = test::output_dir("penink_command");
  for (const std::string texture : {"hatch", "crosshatch", "stipple", "planks"}) {
    const fs::path dir = base / texture;
    const test::ProgramRun run = penink(dir, {"--texture", texture, "--indication", "off"});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_TRUE(run.out.empty() && run.err.empty()) << run.out << run.err;
    for (const char* name : {"penink.svg", "penink.png", "report.json"}) EXPECT_TRUE(fs::is_regular_file(dir / name));
    const nlohmann::json report = read_json(dir / "report.json");
    EXPECT_GT(report["counts"]["layers"]["texture"]["strokes"].get<int>(), 20) << texture;
    if (texture != "stipple") {
      EXPECT_GT(report["counts"]["ink_length_mm"].get<double>(), 100.0) << texture;
    }
    EXPECT_TRUE(report["timings_ms"].contains("hatching"));
    const std::vector<uint8_t> bytes = read_file(dir / "penink.svg");
    const std::string svg(bytes.begin(), bytes.end());
    for (const char* group : {"object-0-texture", "object-0-filler", "object-0-shadow", "object-0-outline"})
      EXPECT_NE(svg.find(group), std::string::npos) << group;
    expect_svg_renders_like_png(dir);
  }
}

TEST(PeninkCommand, TheSameSeedGivesTheSameBytes) {
  const fs::path base = test::output_dir("penink_command_seed");
  ASSERT_EQ(penink(base / "a", {"--seed", "4", "--light", "-2,3,1", "--light", "3,0,2"}).code, 0);
  ASSERT_EQ(penink(base / "b", {"--seed", "4", "--light", "-2,3,1", "--light", "3,0,2"}).code, 0);
  ASSERT_EQ(penink(base / "c", {"--seed", "5", "--light", "-2,3,1", "--light", "3,0,2"}).code, 0);
  EXPECT_EQ(read_file(base / "a" / "penink.svg"), read_file(base / "b" / "penink.svg"));
  EXPECT_EQ(read_file(base / "a" / "penink.png"), read_file(base / "b" / "penink.png"));
  EXPECT_NE(read_file(base / "a" / "penink.svg"), read_file(base / "c" / "penink.svg"));
  // One worker thread gives the same bytes as the default count.
  const test::ProgramRun one = test::run_program(
      "/usr/bin/env", {"RELIEVO_THREADS=1", RELIEVO_BINARY, "penink", sphere_obj().string(), "-o",
                       (base / "d").string(), "--size", "256", "--quiet", "--seed", "4", "--light", "-2,3,1",
                       "--light", "3,0,2"});
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(read_file(base / "a" / "penink.svg"), read_file(base / "d" / "penink.svg"));
}

TEST(PeninkCommand, PlotterOutputIsPenPathsInAShorterOrder) {
  const fs::path dir = test::output_dir("penink_command_plotter") / "out";
  const test::ProgramRun run = penink(dir, {"--plotter", "0.3"});
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json plotter = read_json(dir / "report.json")["plotter"];
  EXPECT_GT(plotter["paths"].get<int>(), 20);
  EXPECT_LT(plotter["pen_up_mm_after"].get<double>(), plotter["pen_up_mm_before"].get<double>());
}

void expect_refused(const fs::path& out, int code, const test::ProgramRun& run) {
  EXPECT_EQ(run.code, code) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(out));
  for (const fs::directory_entry& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(PeninkCommand, MalformedOptionsExitOneAndWriteNothing) {
  const fs::path base = test::output_dir("penink_command_usage");
  const std::vector<std::vector<std::string>> cases = {
      {"--spreading", "9"},      {"--spreading", "nan"},   {"--tone", "constant:2"}, {"--tone", "dark"},
      {"--tone", "constant:"},   {"--directions", "w"},    {"--texture", "wood"},    {"--light", "1,2"},
      {"--thickness", "0"},      {"--env-weight", "1.5"},  {"--planks", "0"},        {"--indication", "maybe"},
      {"--width-mm", "0"},       {"--plotter", "9"},       {"--jitter", "-1"}};
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i][0] + " " + cases[i][1]);
    expect_refused(base / ("out" + std::to_string(i)), 1, penink(base / ("out" + std::to_string(i)), cases[i]));
  }
}

TEST(PeninkCommand, BadInputExitsTwoAndWritesNothing) {
  const fs::path base = test::output_dir("penink_command_input");
  expect_refused(base / "b", 2, penink(base / "b", {}, (base / "missing.obj").string()));
  expect_refused(base / "c", 2, penink(base / "c", {"--env", (base / "missing.png").string()}));
}

// A model without texture coordinates (the teapot), or with degenerate ones (every vt the same point),
// is drawn on a computed parameterisation, with one warning line saying why.
TEST(PeninkCommand, ModelsWithoutUsableTexcoordsGetAComputedDomain) {
  const fs::path base = test::output_dir("penink_command_domain");
  const std::string teapot = std::string(RELIEVO_SOURCE_DIR) + "/models/teapot.obj";
  fs::remove_all(base / "teapot");
  const test::ProgramRun plain = test::run_program(
      RELIEVO_BINARY, {"penink", teapot, "-o", (base / "teapot").string(), "--size", "256"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(plain.err.find("no TEXCOORD_0; computing a parameterisation"), std::string::npos) << plain.err;
  const nlohmann::json report = read_json(base / "teapot" / "report.json");
  EXPECT_EQ(report["domain"]["source"], "computed");
  EXPECT_GT(report["domain"]["charts"].get<int>(), 1);
  EXPECT_GT(report["counts"]["ink_length_mm"].get<double>(), 100.0);

  const fs::path flat = base / "flat.obj";
  {
    std::ofstream out(flat);
    out << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0.5 0.5\nf 1/1 2/1 3/1\nf 1/1 3/1 4/1\n";
  }
  fs::remove_all(base / "flat");
  const test::ProgramRun degenerate = test::run_program(
      RELIEVO_BINARY, {"penink", flat.string(), "-o", (base / "flat").string(), "--size", "128"});
  ASSERT_EQ(degenerate.code, 0) << degenerate.err;
  EXPECT_NE(degenerate.err.find("TEXCOORD_0 is degenerate"), std::string::npos) << degenerate.err;
  EXPECT_EQ(read_json(base / "flat" / "report.json")["domain"]["source"], "computed");
  // --domain computed ignores usable texture coordinates.
  fs::remove_all(base / "sphere");
  ASSERT_EQ(penink(base / "sphere", {"--domain", "computed"}).code, 0);
  EXPECT_EQ(read_json(base / "sphere" / "report.json")["domain"]["source"], "computed");
}

}  // namespace
}  // namespace relievo
