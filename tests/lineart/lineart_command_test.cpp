// `relievo lineart`: its products, the SVG against the PNG through a real SVG renderer, the engraved
// relief (relief.glb read by tinygltf, the print solid closed as OpenMesh sees it), and that bad input
// exits 2 (bad options 1) with one line and writes nothing.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/file_io.h"
#include "core/png.h"
#include "core/report.h"
#include "export/gltf_reader.h"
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
  for (const char* name :
       {"lineart.svg", "lineart.png", "lic.png", "segments.json", "segments.png", "report.json"})
    EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
  // The LIC image is grey where the model is and white around it.
  const Image<Rgba8> lic = read_png_rgba(dir / "lic.png");
  EXPECT_EQ(lic.width, 256);
  EXPECT_EQ(lic.pixels.front(), Rgba8(255, 255, 255, 255));
  EXPECT_LT(lic(128, 128).r, 255);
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

nlohmann::json read_report(const fs::path& path) {
  const std::vector<uint8_t> bytes = read_file(path);
  return nlohmann::json::parse(bytes.begin(), bytes.end());
}

// The triangles of a GLB's only primitive of node `node`, as positions and index triples.
struct GlbTriangles {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
};
GlbTriangles node_triangles(const tinygltf::Model& model, const std::string& node) {
  const int mesh = test::mesh_of_node(model, node);
  EXPECT_GE(mesh, 0) << node;
  if (mesh < 0) return {};
  const tinygltf::Primitive& primitive = model.meshes.at(size_t(mesh)).primitives.at(0);
  return {test::read_accessor<glm::vec3>(model, primitive.attributes.at("POSITION")),
          test::read_indices(model, primitive)};
}

// Closed as OpenMesh sees it: every face accepted (no complex edge or vertex), no boundary half-edge,
// no vertex left alone.
bool closed_in_openmesh(const GlbTriangles& solid) {
  OpenMesh::TriMesh_ArrayKernelT<> mesh;
  std::vector<OpenMesh::VertexHandle> vertices;
  for (const glm::vec3& p : solid.positions) vertices.push_back(mesh.add_vertex({p.x, p.y, p.z}));
  for (size_t i = 0; i + 2 < solid.indices.size(); i += 3)
    if (!mesh.add_face(vertices[solid.indices[i]], vertices[solid.indices[i + 1]],
                       vertices[solid.indices[i + 2]])
             .is_valid())
      return false;
  for (const auto& h : mesh.halfedges())
    if (h.is_boundary()) return false;
  for (const auto& v : mesh.vertices())
    if (v.valence() == 0) return false;
  return mesh.n_faces() > 0;
}

TEST(LineartCommand, ReliefEngravesTheVisibleInkAndItsSolidIsClosed) {
  const fs::path base = test::output_dir("lineart_command_relief");
  ASSERT_EQ(lineart(base / "plain", {"--width-mm", "120"}).code, 0);
  const test::ProgramRun run = lineart(base / "relief", {"--relief", "--solid", "--width-mm", "120"});
  ASSERT_EQ(run.code, 0) << run.err;
  const fs::path dir = base / "relief";
  // The drawing itself is the same with or without the relief.
  for (const char* name : {"lineart.svg", "lineart.png", "lic.png", "segments.json", "segments.png"})
    EXPECT_EQ(read_file(dir / name), read_file(base / "plain" / name)) << name;

  const nlohmann::json relief = read_report(dir / "report.json")["relief"];
  ASSERT_TRUE(relief.is_object());
  EXPECT_GT(relief["ridges"].get<int>(), 50);
  EXPECT_GE(relief["pieces"].get<int>(), relief["ridges"].get<int>() / 2);
  const tinygltf::Model glb = test::read_glb(dir / "relief.glb");
  const GlbTriangles strokes = node_triangles(glb, "strokes");
  EXPECT_EQ(strokes.indices.size(), 3 * relief["triangles"].get<size_t>());
  EXPECT_GE(test::mesh_of_node(glb, "canvas"), 0);  // the plate
  float top = 0.0f;
  for (const glm::vec3& p : strokes.positions) top = std::max(top, p.z);
  EXPECT_GT(top, 0.0f);
  EXPECT_NEAR(top, relief["ridge_height_max"].get<float>(), 1e-6f);

  // The ridges stand where the drawing is dark: the mean ink under raised texels against elsewhere.
  const Image<uint16_t> height = read_png16(dir / "height.png");
  const Image<Rgba8> drawing = read_png_rgba(dir / "lineart.png");
  ASSERT_EQ(height.width, drawing.width);
  double ink_raised = 0.0, ink_flat = 0.0;
  size_t raised = 0;
  for (size_t i = 0; i < height.pixels.size(); ++i) {
    const double ink = 1.0 - double(drawing.pixels[i].r) / 255.0;
    (height.pixels[i] > 0 ? ink_raised : ink_flat) += ink;
    raised += height.pixels[i] > 0;
  }
  ASSERT_GT(raised, 0u);
  EXPECT_GT(ink_raised / double(raised), 0.3);
  EXPECT_LT(ink_flat / double(height.pixels.size() - raised), 0.05);

  const GlbTriangles solid = node_triangles(test::read_glb(dir / "relief_solid.glb"), "relief_solid");
  EXPECT_TRUE(closed_in_openmesh(solid));
  float width = 0.0f;
  for (const glm::vec3& p : solid.positions) width = std::max(width, p.x);
  EXPECT_NEAR(width, 0.120f, 1e-5f);  // --width-mm, in metres
  EXPECT_TRUE(relief["solid"]["closed"].get<bool>());
  EXPECT_GT(relief["solid"]["volume_mm3"].get<double>(), 0.0);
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

TEST(LineartCommand, ReliefOptionsWithoutReliefOrOutOfRangeAreUsageErrors) {
  const fs::path base = test::output_dir("lineart_command_relief_usage");
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--solid"},
                                             {"--ridge-height", "0.004"},
                                             {"--material", "clay"},
                                             {"--relief", "--ridge-height", "0.5"},
                                             {"--relief", "--ridge-height", "nan"},
                                             {"--relief", "--material", "oil"}}) {
    const test::ProgramRun run = lineart(base / "out", bad);
    EXPECT_EQ(run.code, 1) << bad[0] << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(base / "out"));
    for (const fs::directory_entry& e : fs::directory_iterator(base))
      EXPECT_EQ(e.path().filename().string().find(".out.tmp"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace relievo
