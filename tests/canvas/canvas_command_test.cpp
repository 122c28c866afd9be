// `relievo canvas`: the files it writes, its exit codes, and that failures write nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/file_io.h"
#include "core/png.h"
#include "core/report.h"
#include "helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

// Linear → sRGB 8-bit, as the layer images encode colours.
uint8_t to_rgb8_srgb(float linear) {
  const float s = linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(std::clamp(s, 0.0f, 1.0f) * 255.0f));
}

// Runs the relievo binary; returns its exit code, stderr in *err.
int run(const std::string& arguments, const fs::path& /*dir*/, std::string* err) {
  const test::ProgramRun r = test::run_program_line(RELIEVO_BINARY, arguments);
  *err = r.err;
  return r.code;
}

// A painted cube as OBJ with `v x y z r g b` colours (red rising with x).
fs::path write_cube(const fs::path& dir) {
  const Mesh cube = test::make_cube(1.0f);
  std::ostringstream obj;
  for (const glm::vec3& p : cube.positions)
    obj << "v " << p.x << " " << p.y << " " << p.z << " " << (p.x > 0 ? 1 : 0) << " 0.5 0.2\n";
  for (const glm::uvec3& t : cube.triangles)
    obj << "f " << t.x + 1 << " " << t.y + 1 << " " << t.z + 1 << "\n";
  const fs::path path = dir / "cube.obj";
  write_file_atomic(path, obj.str());
  return path;
}

const char* const kLayers[] = {"shade.png",   "albedo.png", "target.png", "normal.png",
                               "depth.png",   "detail.png", "silhouette_distance.png",
                               "tangent.png", "report.json"};

TEST(CanvasCommand, WritesEveryLayerAndAReport) {
  const fs::path dir = test::output_dir("canvas_command_layers");
  const fs::path model = write_cube(dir);
  std::string err;
  ASSERT_EQ(run("canvas " + model.string() + " -o " + (dir / "out").string() +
                    " --size 96 --yaw 20 --pitch 25 --quiet",
                dir, &err),
            0)
      << err;
  EXPECT_EQ(err, "");  // --quiet: no warnings
  for (const char* name : kLayers) EXPECT_TRUE(fs::is_regular_file(dir / "out" / name)) << name;
  const Image<Rgba8> shade = read_png_rgba(dir / "out" / "shade.png");
  EXPECT_EQ(shade.width, 96);
  EXPECT_EQ(shade.height, 96);
  const nlohmann::json report = read_json(dir / "out" / "report.json");
  EXPECT_GT(report["counts"]["covered_pixels"].get<int>(), 1000);
  EXPECT_EQ(report["counts"]["triangles_culled"].get<int>(), 6);
  EXPECT_EQ(report["parameters"]["size"].get<int>(), 96);
  EXPECT_TRUE(report["timings_ms"].contains("raster"));
  EXPECT_TRUE(report["timings_ms"].contains("canvas"));
  EXPECT_TRUE(report["timings_ms"].contains("write"));
  // The detail layer carries the painted red (0 at x = -1, 1 at x = +1): the visible +x face is all 255,
  // the front face fades to near 0 at its left edge.
  const Image<Rgba8> detail = read_png_rgba(dir / "out" / "detail.png");
  const Image<Rgba8> albedo = read_png_rgba(dir / "out" / "albedo.png");
  int lowest = 255, highest = 0;
  for (size_t i = 0; i < detail.pixels.size(); ++i) {
    if (albedo.pixels[i] == Rgba8(0, 0, 0, 255)) continue;  // background
    lowest = std::min(lowest, int(detail.pixels[i].r));
    highest = std::max(highest, int(detail.pixels[i].r));
  }
  EXPECT_LT(lowest, 30);
  EXPECT_EQ(highest, 255);
}

TEST(CanvasCommand, MissingTextureIsAWarningNotAFailure) {
  const fs::path dir = test::output_dir("canvas_command_missing_texture");
  write_file_atomic(dir / "quad.mtl", std::string("newmtl m\nKd 0.2 0.4 0.6\nmap_Kd gone.png\n"));
  write_file_atomic(dir / "quad.obj", std::string("mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\n"
                                                  "f 1/1 2/2 3/3 4/4\n"));
  std::string err;
  ASSERT_EQ(run("canvas " + (dir / "quad.obj").string() + " -o " + (dir / "out").string() + " --size 64 --yaw 0 --pitch 0",
                dir, &err),
            0)
      << err;
  EXPECT_NE(err.find("gone.png"), std::string::npos) << err;
  const nlohmann::json report = read_json(dir / "out" / "report.json");
  bool reported = false;
  for (const auto& w : report["load"]["warnings"]) reported = reported || w.get<std::string>().find("gone.png") != std::string::npos;
  EXPECT_TRUE(reported) << report["load"].dump();
  // The material's Kd stands in for the texture.
  const Image<Rgba8> albedo = read_png_rgba(dir / "out" / "albedo.png");
  EXPECT_EQ(albedo(32, 32), Rgba8(to_rgb8_srgb(0.2f), to_rgb8_srgb(0.4f), to_rgb8_srgb(0.6f), 255));
}

TEST(CanvasCommand, AlbedoOptionsChooseTheColours) {
  // The cube's vertex colours (red rising with x) become the albedo only with --albedo vertex; --albedo
  // base paints --base-color; the default (auto) takes the base colour too, as the cube has no material.
  const fs::path dir = test::output_dir("canvas_command_albedo");
  const fs::path model = write_cube(dir);
  std::string err;
  const auto centre_albedo = [&](const std::string& options) {
    const fs::path out = dir / ("out" + std::to_string(std::hash<std::string>()(options) % 100000));
    EXPECT_EQ(run("canvas " + model.string() + " -o " + out.string() + " --size 64 --yaw 0 --pitch 0 -q " + options,
                  dir, &err),
              0)
        << err;
    return read_png_rgba(out / "albedo.png")(32, 32);
  };
  EXPECT_EQ(centre_albedo("--albedo base --base-color 0.2,0.4,0.6"),
            Rgba8(to_rgb8_srgb(0.2f), to_rgb8_srgb(0.4f), to_rgb8_srgb(0.6f), 255));
  EXPECT_EQ(centre_albedo("--base-color 0.2,0.4,0.6"), centre_albedo("--albedo base --base-color 0.2,0.4,0.6"));
  const Rgba8 vertex = centre_albedo("--albedo vertex");
  EXPECT_EQ(int(vertex.g), int(to_rgb8_srgb(0.5f)));
  EXPECT_EQ(int(vertex.b), int(to_rgb8_srgb(0.2f)));
  EXPECT_NE(run("canvas " + model.string() + " -o " + (dir / "bad").string() + " --albedo paint", dir, &err), 0);
  EXPECT_FALSE(fs::exists(dir / "bad"));
  EXPECT_EQ(run("canvas " + model.string() + " -o " + (dir / "bad").string() + " --base-color 2,0,0", dir, &err), 1);
}

TEST(CanvasCommand, SameInputSameImages) {
  const fs::path dir = test::output_dir("canvas_command_determinism");
  const fs::path model = write_cube(dir);
  std::string err;
  for (const char* out : {"a", "b"})
    ASSERT_EQ(run("canvas " + model.string() + " -o " + (dir / out).string() + " --size 64 --light 1,2,3 -q",
                  dir, &err),
              0)
        << err;
  for (const char* name : kLayers) {
    if (std::string(name) == "report.json") continue;  // carries timings
    EXPECT_EQ(read_file(dir / "a" / name), read_file(dir / "b" / name)) << name;
  }
}

TEST(CanvasCommand, WarnsOnceWithoutVertexColours) {
  const fs::path dir = test::output_dir("canvas_command_no_colours");
  write_file_atomic(dir / "tri.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  std::string err;
  ASSERT_EQ(run("canvas " + (dir / "tri.obj").string() + " -o " + (dir / "out").string() +
                    " --size 32 --yaw 0 --pitch 0",
                dir, &err),
            0)
      << err;
  EXPECT_NE(err.find("no vertex colours"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(CanvasCommand, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const fs::path dir = test::output_dir("canvas_command_bad_input");
  // A single triangle seen from behind covers no pixel (back faces are culled).
  write_file_atomic(dir / "tri.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  std::string err;
  EXPECT_EQ(run("canvas " + (dir / "tri.obj").string() + " -o " + (dir / "out").string() +
                    " --size 32 --yaw 180 -q",
                dir, &err),
            2);
  EXPECT_NE(err.find("covers no pixel"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(run("canvas " + (dir / "missing.obj").string() + " -o " + (dir / "out").string(), dir, &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CanvasCommand, UsageErrorsExitOne) {
  const fs::path dir = test::output_dir("canvas_command_usage");
  const fs::path model = write_cube(dir);
  std::string err;
  EXPECT_EQ(run("canvas " + model.string() + " -o " + (dir / "out").string() + " --light 1,2", dir, &err), 1);
  EXPECT_EQ(run("canvas " + model.string() + " -o " + (dir / "out").string() + " --pitch 95", dir, &err), 1);
  EXPECT_EQ(run("canvas " + model.string() + " -o " + (dir / "out").string() + " --light 1,nan,2", dir, &err),
            1);
  EXPECT_NE(err.find("--light"), std::string::npos) << err;
  EXPECT_EQ(run("canvas " + model.string() + " -o " + (dir / "out").string() + " --light 1,2,1e7", dir, &err),
            1);
  EXPECT_EQ(run("canvas " + model.string(), dir, &err), 1);  // no -o
  EXPECT_EQ(run("canvas " + model.string() + " -o ''", dir, &err), 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(run("canvas --help", dir, &err), 0);
}

TEST(CanvasCommand, RendersSharedModels) {
  const fs::path models = test::shared_models_dir();
  if (models.empty()) GTEST_SKIP() << "shared models folder absent: " << RELIEVO_SHARED_MODELS_DIR;
  const fs::path dir = test::output_dir("canvas_command_shared");
  for (const char* name : {"spot.obj", "suzanne.obj", "BoxVertexColors.gltf"}) {
    if (!fs::exists(models / name)) continue;
    std::string err;
    EXPECT_EQ(run("canvas " + (models / name).string() + " -o " + (dir / name).string() + " --size 128 -q",
                  dir, &err),
              0)
        << name << ": " << err;
    const nlohmann::json report = read_json(dir / name / "report.json");
    EXPECT_GT(report["counts"]["covered_pixels"].get<int>(), 2000) << name;
  }
}

}  // namespace
}  // namespace relievo
