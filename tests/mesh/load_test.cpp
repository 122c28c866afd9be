// load_mesh on bad input (one test per case) and on the real-world models in ../shared/models.
#include "mesh/load.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "helpers.h"
#include "mesh_test_files.h"

namespace relievo {
namespace {

using test::write_bytes;
using test::write_text;

const char* const kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

// Expects load_mesh to throw an InputError whose one-line message names the file and contains `reason`.
void expect_input_error(const std::filesystem::path& path, const std::string& reason) {
  try {
    load_mesh(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

TEST(LoadMesh, MissingFile) {
  expect_input_error(test::output_dir("load_missing") / "nothing-here.obj", "no such file");
}

TEST(LoadMesh, EmptyFile) {
  const auto dir = test::output_dir("load_empty");
  for (const char* name : {"empty.obj", "empty.ply", "empty.glb"})
    expect_input_error(write_text(dir / name, ""), "empty file");
}

TEST(LoadMesh, TruncatedFile) {
  const auto dir = test::output_dir("load_truncated");
  std::vector<uint8_t> ply = test::square_binary_ply();
  ply.resize(ply.size() - 7);  // inside the last face
  expect_input_error(write_bytes(dir / "square.ply", ply), "truncated");
  std::vector<uint8_t> header_only = test::square_binary_ply();
  header_only.resize(std::string_view(reinterpret_cast<const char*>(header_only.data()), header_only.size())
                         .find("end_header") +
                     11);
  expect_input_error(write_bytes(dir / "header_only.ply", header_only), "truncated");
  expect_input_error(write_text(dir / "square.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n"), "truncated");
  expect_input_error(
      write_text(dir / "facet.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0"),
      "truncated");
}

TEST(LoadMesh, RandomBytes) {
  const auto dir = test::output_dir("load_random");
  uint64_t seed = 1;
  for (const char* name : {"noise.obj", "noise.ply", "noise.off", "noise.stl", "noise.gltf", "noise.glb"}) {
    SCOPED_TRACE(name);
    const auto path = write_bytes(dir / name, test::random_bytes(4096, seed++));
    expect_input_error(path, "");
  }
}

TEST(LoadMesh, UnknownExtension) {
  const auto dir = test::output_dir("load_extension");
  expect_input_error(write_text(dir / "triangle.xyz", kTriangleObj), "unknown model format '.xyz'");
  expect_input_error(write_text(dir / "triangle", kTriangleObj), "no file extension");
}

TEST(LoadMesh, NanCoordinates) {
  const auto dir = test::output_dir("load_nan");
  expect_input_error(write_text(dir / "nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                     "not a finite number");
  expect_input_error(
      write_bytes(dir / "nan.ply", test::square_binary_ply(std::numeric_limits<float>::quiet_NaN())),
      "non-finite");
  expect_input_error(write_text(dir / "nan.off", "OFF\n3 1 0\n0 0 0\n1 0 NaN\n0 1 0\n3 0 1 2\n"),
                     "non-finite");
}

TEST(LoadMesh, InfCoordinates) {
  const auto dir = test::output_dir("load_inf");
  expect_input_error(write_text(dir / "inf.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n"),
                     "not a finite number");
  expect_input_error(
      write_bytes(dir / "inf.ply", test::square_binary_ply(std::numeric_limits<float>::infinity())),
      "non-finite");
  expect_input_error(write_text(dir / "inf.stl",
                                "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 inf 0\n"
                                "vertex 0 1 0\nendloop\nendfacet\nendsolid s\n"),
                     "not finite");
}

TEST(LoadMesh, OutOfRangeFaceIndices) {
  const auto dir = test::output_dir("load_range");
  expect_input_error(write_text(dir / "high.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
                     "line 4: face refers to vertex 4");
  expect_input_error(write_text(dir / "negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"),
                     "face refers to vertex -4");
  expect_input_error(write_bytes(dir / "high.ply", test::square_binary_ply(0.0f, 9)), "refers to vertex 9");
  expect_input_error(write_bytes(dir / "negative.ply", test::square_binary_ply(0.0f, -1)),
                     "refers to vertex -1");
  expect_input_error(write_text(dir / "high.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                     "refers to vertex 3");
}

TEST(LoadMesh, NoFaces) {
  const auto dir = test::output_dir("load_no_faces");
  expect_input_error(write_text(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  expect_input_error(write_text(dir / "points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
  expect_input_error(write_text(dir / "text.obj", "hello world\n"), "no vertices and no faces");
}

TEST(LoadMesh, OnlyDegenerateFaces) {
  const auto dir = test::output_dir("load_degenerate");
  expect_input_error(write_text(dir / "line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 3 2\n"),
                     "all 2 faces are degenerate");
}

TEST(LoadMesh, ZeroAreaFacesDroppedAndCounted) {
  const auto dir = test::output_dir("load_zero_area");
  // A good triangle, a collinear one, and one that repeats a vertex.
  const auto path =
      write_text(dir / "mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 2 1 4\nf 1 2 2\n");
  const LoadedMesh loaded = load_mesh(path);
  EXPECT_EQ(loaded.report.faces, 1u);
  EXPECT_EQ(loaded.report.faces_dropped, 2u);
  EXPECT_EQ(loaded.mesh.face_count(), 1u);
  EXPECT_EQ(loaded.report.vertices_removed, 1u);  // vertex 4 only belonged to a dropped face
  EXPECT_EQ(loaded.mesh.vertex_count(), 3u);
}

TEST(LoadMesh, WithoutColoursIsGreyAndWarns) {
  const auto dir = test::output_dir("load_grey");
  const auto path = write_text(dir / "triangle.obj", kTriangleObj);
  const LoadedMesh loaded = load_mesh(path);
  EXPECT_FALSE(loaded.report.had_colors);
  for (const glm::vec4& c : loaded.mesh.colors) EXPECT_EQ(c, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  const std::string warning = missing_colors_warning(path);
  EXPECT_NE(warning.find(path.string()), std::string::npos);
  EXPECT_EQ(warning.find('\n'), std::string::npos);
}

// --- the real-world models ------------------------------------------------------------------------

struct SharedModel {
  const char* name;
  size_t vertices;  // expected order of magnitude (within a factor of two)
  size_t faces;
};

TEST(LoadMesh, EverySharedModelLoads) {
  const auto dir = test::shared_models_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/models is absent; the real-world model tests need it";
  const SharedModel models[] = {{"spot.obj", 2930, 5856},     {"teapot.obj", 3644, 6320},
                                {"suzanne.obj", 507, 968},    {"stanford-bunny.obj", 35947, 69451},
                                {"fandisk.obj", 6475, 12946}, {"BoxVertexColors.gltf", 24, 12}};
  for (const SharedModel& model : models) {
    SCOPED_TRACE(model.name);
    const LoadedMesh loaded = load_mesh(dir / model.name);
    EXPECT_GT(loaded.report.vertices, model.vertices / 2);
    EXPECT_LT(loaded.report.vertices, model.vertices * 2);
    EXPECT_GT(loaded.report.faces, model.faces / 2);
    EXPECT_LT(loaded.report.faces, model.faces * 2);
    EXPECT_EQ(loaded.mesh.normals.size(), loaded.mesh.vertex_count());
    EXPECT_EQ(loaded.mesh.colors.size(), loaded.mesh.vertex_count());
    for (const glm::vec3& n : loaded.mesh.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
    for (const glm::uvec3& t : loaded.mesh.triangles)
      ASSERT_LT(std::max({t.x, t.y, t.z}), loaded.mesh.vertex_count());
  }
}

TEST(LoadMesh, SuzanneQuadsAreTriangulated) {
  const auto dir = test::shared_models_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/models is absent; the real-world model tests need it";
  const LoadedMesh loaded = load_mesh(dir / "suzanne.obj");
  EXPECT_GT(loaded.report.polygons_triangulated, 0u);
  EXPECT_GT(loaded.report.faces, 500u);  // 500 faces in the file, most of them quads
  EXPECT_TRUE(loaded.report.had_normals);
}

TEST(LoadMesh, BoxVertexColorsReadsColours) {
  const auto dir = test::shared_models_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/models is absent; the real-world model tests need it";
  const LoadedMesh loaded = load_mesh(dir / "BoxVertexColors.gltf");
  EXPECT_EQ(loaded.report.format, "gltf");
  EXPECT_TRUE(loaded.report.had_colors);
  EXPECT_TRUE(loaded.report.had_normals);
  EXPECT_EQ(loaded.report.faces, 12u);
  size_t not_grey = 0;
  glm::vec4 lo(1.0f), hi(0.0f);
  for (const glm::vec4& c : loaded.mesh.colors) {
    not_grey += glm::any(glm::greaterThan(glm::abs(c - glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), glm::vec4(0.01f)));
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  EXPECT_EQ(not_grey, loaded.mesh.colors.size());
  EXPECT_LT(lo.r, 0.1f);  // the sample's colours span black to white in every channel
  EXPECT_GT(hi.r, 0.9f);
}

}  // namespace
}  // namespace relievo
