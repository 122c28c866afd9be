// `relievo strokes` end to end: the real binary, its files, its exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/png.h"
#include "core/report.h"
#include "helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

// Runs `relievo <args>` (a word list as written), capturing both streams.
test::ProgramRun relievo(const std::string& args) {
  return test::run_program_line(RELIEVO_BINARY, args);
}

// A half-red sphere as an OBJ with vertex colours ("v x y z r g b").
fs::path write_sphere(const fs::path& dir) {
  const Mesh m = test::make_sphere(1.0f, 24, 48, true);
  const fs::path path = dir / "sphere.obj";
  std::ofstream out(path);
  for (size_t i = 0; i < m.positions.size(); ++i)
    out << "v " << m.positions[i].x << ' ' << m.positions[i].y << ' ' << m.positions[i].z << ' '
        << m.colors[i].r << ' ' << m.colors[i].g << ' ' << m.colors[i].b << '\n';
  for (const glm::uvec3& t : m.triangles) out << "f " << t.x + 1 << ' ' << t.y + 1 << ' ' << t.z + 1 << '\n';
  return path;
}

std::vector<uint8_t> bytes(const fs::path& p) {
  return read_file(p);
}

TEST(StrokesCommand, WritesImagesStrokesJsonAndReport) {
  const fs::path dir = test::output_dir("strokes_command");
  const fs::path model = write_sphere(dir);
  const test::ProgramRun run =
      relievo("strokes " + model.string() + " -o " + (dir / "out").string() + " --size 160 --quiet");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;  // --quiet: no warnings
  for (const char* name : {"strokes.png", "seeds.png", "groups.png"}) {
    const Image<Rgba8> image = read_png_rgba(dir / "out" / name);
    EXPECT_EQ(image.width, 160);
    EXPECT_EQ(image.height, 160);
  }
  const nlohmann::json json = read_json(dir / "out" / "strokes.json");
  EXPECT_EQ(json["canvas"]["width"], 160);
  EXPECT_EQ(json["canvas"]["height"], 160);
  const auto& strokes = json["strokes"];
  ASSERT_GT(strokes.size(), 50u);
  EXPECT_EQ(json["seeds"].size(), strokes.size());
  for (const auto& s : strokes) {
    for (const char* key : {"x", "y", "dx", "dy", "length", "width", "weight"})
      ASSERT_TRUE(s[key].is_number()) << key;
    ASSERT_EQ(s["rgb"].size(), 3u);
    EXPECT_GE(double(s["x"]), 0.0);
    EXPECT_LT(double(s["x"]), 160.0);
    EXPECT_GE(double(s["length"]), double(s["width"]));
  }
  for (const auto& s : json["seeds"])
    for (const char* key : {"x", "y", "radius", "detail"}) ASSERT_TRUE(s[key].is_number()) << key;
  std::vector<int> seen(strokes.size(), 0);
  for (const auto& g : json["groups"])
    for (const auto& i : g) ++seen.at(size_t(i));
  for (int s : seen) EXPECT_EQ(s, 1);
  const nlohmann::json report = read_json(dir / "out" / "report.json");
  EXPECT_EQ(report["counts"]["strokes"], strokes.size());
  EXPECT_EQ(report["counts"]["groups"], json["groups"].size());
  EXPECT_GE(double(report["counts"]["painted_fraction"]), 0.99);
  EXPECT_TRUE(report["timings_ms"]["sample"].is_number());
}

TEST(StrokesCommand, SameSeedSameBytesOtherSeedOtherStrokes) {
  const fs::path dir = test::output_dir("strokes_command_seed");
  const fs::path model = write_sphere(dir);
  for (const char* out : {"a", "b"})
    ASSERT_EQ(
        relievo("strokes " + model.string() + " -o " + (dir / out).string() + " --size 128 --seed 5 -q").code,
        0);
  ASSERT_EQ(
      relievo("strokes " + model.string() + " -o " + (dir / "c").string() + " --size 128 --seed 6 -q").code,
      0);
  for (const char* name : {"strokes.json", "strokes.png", "seeds.png", "groups.png"})
    EXPECT_EQ(bytes(dir / "a" / name), bytes(dir / "b" / name)) << name;
  EXPECT_NE(bytes(dir / "a" / "strokes.json"), bytes(dir / "c" / "strokes.json"));
}

TEST(StrokesCommand, DirectionAndMergeOptions) {
  const fs::path dir = test::output_dir("strokes_command_options");
  const fs::path model = write_sphere(dir);
  for (const char* direction : {"gradient", "curvature"}) {
    const test::ProgramRun run = relievo("strokes " + model.string() + " -o " + (dir / direction).string() +
                                         " --size 128 --direction " + direction +
                                         " --angle 30 --window 16 --r-min 2 --r-max 6 --k 20 -q");
    ASSERT_EQ(run.code, 0) << run.err;
    const nlohmann::json report = read_json(dir / direction / "report.json");
    EXPECT_EQ(report["parameters"]["direction"], direction);
    EXPECT_EQ(report["parameters"]["window_length"], 16.0);
  }
}

TEST(StrokesCommand, BadInputFailsCleanly) {
  const fs::path dir = test::output_dir("strokes_command_bad");
  const fs::path garbage = dir / "garbage.obj";
  write_file_atomic(garbage, std::string("v 1 2\nf 1 2 9\nthis is not a mesh\n"));
  for (const std::string& model : {(dir / "missing.obj").string(), garbage.string()}) {
    const test::ProgramRun run = relievo("strokes " + model + " -o " + (dir / "out").string());
    EXPECT_EQ(run.code, 2) << run.err;
    EXPECT_EQ(run.err.rfind("relievo: error: ", 0), 0u) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "strokes.json"));
  }
  const fs::path model = write_sphere(dir);
  EXPECT_EQ(
      relievo("strokes " + model.string() + " -o " + (dir / "out").string() + " --r-min 6 --r-max 3").code,
      1);
  EXPECT_EQ(
      relievo("strokes " + model.string() + " -o " + (dir / "out").string() + " --direction sideways").code,
      1);
  EXPECT_EQ(relievo("strokes " + model.string()).code, 1);  // -o is required
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(relievo("strokes --help").code, 0);
}

}  // namespace
}  // namespace relievo
