// save_mesh: PLY and GLB round trips through load_mesh, deterministic bytes, atomic writes, bad input.
#include "mesh/save.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/png.h"
#include "helpers.h"
#include "texture_helpers.h"
#include "mesh/load.h"

namespace relievo {
namespace {

// A sphere with a smooth colour field and two objects (the +y and -y halves' faces).
Mesh painted_sphere() {
  Mesh mesh = test::make_sphere(1.5f, 12, 24);
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    mesh.colors[i] = glm::vec4(0.5f + 0.3f * p.x, 0.5f + 0.3f * p.y, 0.5f - 0.3f * p.z, 1.0f);
  }
  for (const glm::uvec3& t : mesh.triangles)
    mesh.face_objects.push_back(mesh.positions[t.x].y > 0.0f ? 1u : 0u);
  return mesh;
}

void expect_same_geometry(const Mesh& saved, const Mesh& loaded, float colour_tolerance) {
  ASSERT_EQ(loaded.vertex_count(), saved.vertex_count());
  ASSERT_EQ(loaded.face_count(), saved.face_count());
  for (size_t i = 0; i < saved.vertex_count(); ++i) {
    EXPECT_EQ(loaded.positions[i], saved.positions[i]);
    EXPECT_NEAR(glm::distance(loaded.normals[i], saved.normals[i]), 0.0f, 1e-6f);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(loaded.colors[i][k], saved.colors[i][k], colour_tolerance);
  }
  for (size_t f = 0; f < saved.face_count(); ++f) EXPECT_EQ(loaded.object_of(f), saved.object_of(f));
}

TEST(SaveMesh, PlyRoundTrip) {
  const auto dir = test::output_dir("save_ply");
  const Mesh mesh = painted_sphere();
  save_mesh(dir / "sphere.ply", mesh);
  const LoadedMesh loaded = load_mesh(dir / "sphere.ply");
  EXPECT_TRUE(loaded.report.had_colors);
  EXPECT_TRUE(loaded.report.had_normals);
  EXPECT_EQ(loaded.report.objects, 2u);
  expect_same_geometry(mesh, loaded.mesh, 0.5f / 255.0f + 1e-6f);  // 8-bit colours
  for (size_t f = 0; f < mesh.face_count(); ++f) EXPECT_EQ(loaded.mesh.triangles[f], mesh.triangles[f]);
}

TEST(SaveMesh, GlbRoundTrip) {
  const auto dir = test::output_dir("save_glb");
  Mesh mesh = painted_sphere();
  mesh.face_objects.assign(mesh.face_count(), 0u);  // one object keeps the vertex order
  save_mesh(dir / "sphere.glb", mesh);
  const LoadedMesh loaded = load_mesh(dir / "sphere.glb");
  EXPECT_EQ(loaded.report.format, "glb");
  EXPECT_TRUE(loaded.report.had_colors);
  EXPECT_TRUE(loaded.report.had_normals);
  expect_same_geometry(mesh, loaded.mesh, 0.0f);  // float colours
}

TEST(SaveMesh, GlbKeepsObjects) {
  const auto dir = test::output_dir("save_glb_objects");
  const Mesh mesh = painted_sphere();
  save_mesh(dir / "sphere.glb", mesh);
  const LoadedMesh loaded = load_mesh(dir / "sphere.glb");
  EXPECT_EQ(loaded.report.objects, 2u);
  EXPECT_EQ(loaded.report.faces, mesh.face_count());
  size_t upper = 0, upper_loaded = 0;
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    upper += mesh.object_of(f);
    upper_loaded += loaded.mesh.object_of(f);
  }
  EXPECT_EQ(upper_loaded, upper);
}

TEST(SaveMesh, SameMeshSameBytes) {
  const Mesh mesh = painted_sphere();
  EXPECT_EQ(encode_ply(mesh), encode_ply(mesh));
  EXPECT_EQ(encode_glb(mesh), encode_glb(mesh));
}

TEST(SaveMesh, UnknownExtensionWritesNothing) {
  const auto dir = test::output_dir("save_unknown");
  EXPECT_THROW(save_mesh(dir / "sphere.stl", painted_sphere()), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(SaveMesh, ObjKeepsColoursTextureCoordinatesAndMaterials) {
  const auto dir = test::output_dir("save_obj");
  write_png(dir / "checker.png", test::checkerboard());
  Mesh quad = test::make_textured_quad(test::checkerboard());
  quad.textures[0].source = (dir / "checker.png").string();
  quad.colors = {{0.1f, 0.2f, 0.3f, 1.0f}, {0.4f, 0.5f, 0.6f, 1.0f}, {0.7f, 0.8f, 0.9f, 1.0f}, {1, 0, 0.5f, 1}};
  MeshMaterial plain;
  plain.name = "plain";
  plain.base_color = {0.25f, 0.5f, 0.75f, 1.0f};
  quad.materials.push_back(plain);
  quad.face_materials = {1, 0};
  save_mesh(dir / "quad.obj", quad);
  ASSERT_TRUE(std::filesystem::exists(dir / "quad.mtl"));
  const LoadedMesh loaded = load_mesh(dir / "quad.obj");
  EXPECT_TRUE(loaded.report.warnings.empty());
  const Mesh& m = loaded.mesh;
  ASSERT_EQ(m.positions.size(), 4u);
  for (size_t v = 0; v < 4; ++v) EXPECT_NEAR(glm::distance(m.colors[v], quad.colors[v]), 0.0f, 1e-5f);
  EXPECT_EQ(m.triangles, quad.triangles);
  ASSERT_EQ(m.materials.size(), 2u);
  // Materials come back in order of first use: face 0's "plain" first.
  EXPECT_EQ(m.materials[0].name, "plain");
  EXPECT_EQ(m.materials[0].texture, -1);
  EXPECT_NEAR(m.materials[0].base_color.b, 0.75f, 1e-6f);
  EXPECT_EQ(m.materials[1].texture, 0);
  EXPECT_EQ(m.face_materials, std::vector<int32_t>({0, 1}));
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].image.pixels, test::checkerboard().pixels);
  ASSERT_EQ(m.corner_texcoords.size(), 1u);
  for (size_t f = 0; f < 2; ++f)
    for (size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(glm::distance(m.corner_texcoords[0][f][k], quad.corner_texcoords[0][f][k]), 0.0f, 1e-6f);
}

TEST(SaveMesh, LeavesNoTemporaryFiles) {
  const auto dir = test::output_dir("save_atomic");
  save_mesh(dir / "a.ply", painted_sphere());
  save_mesh(dir / "a.glb", painted_sphere());
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2u);
}

TEST(SaveMesh, InconsistentMeshIsAnError) {
  const auto dir = test::output_dir("save_inconsistent");
  Mesh mesh = painted_sphere();
  mesh.colors.pop_back();
  EXPECT_THROW(save_mesh(dir / "bad.ply", mesh), GeometryError);
  mesh = painted_sphere();
  mesh.triangles[0].x = uint32_t(mesh.vertex_count());
  EXPECT_THROW(save_mesh(dir / "bad.glb", mesh), GeometryError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(SaveMesh, MissingNormalsAndColoursAreFilled) {
  const auto dir = test::output_dir("save_fill");
  Mesh mesh = test::make_cube();
  mesh.normals.clear();
  mesh.colors.clear();
  save_mesh(dir / "cube.ply", mesh);
  const LoadedMesh loaded = load_mesh(dir / "cube.ply");
  for (const glm::vec4& c : loaded.mesh.colors) EXPECT_NEAR(c.r, 0.5f, 1.0f / 255.0f);
  for (size_t i = 0; i < mesh.vertex_count(); ++i)  // a cube corner's angle-weighted normal is the diagonal
    EXPECT_NEAR(glm::dot(loaded.mesh.normals[i], glm::normalize(mesh.positions[i])), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace relievo
