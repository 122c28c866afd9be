// Materials and textures read from glTF/GLB: base colour factors, textures in data URIs, GLB buffer
// views and external files, samplers, KHR_texture_transform, several materials, and the warnings (never
// failures) for missing, refused or broken images.
#include <gtest/gtest.h>

#include "helpers.h"
#include "mesh/load.h"
#include "mesh_test_files.h"
#include "texture_helpers.h"
#include "textured_gltf.h"

namespace relievo {
namespace {

using test::GltfTestBuilder;

// A quad with one textured material whose image is `image`; `write` saves the file and returns its path.
LoadedMesh load_quad_with_image(const std::string& name, const nlohmann::json& image, bool glb = false,
                                const std::vector<uint8_t>& view_bytes = {}) {
  const auto dir = test::output_dir(name);
  GltfTestBuilder b;
  const int mesh = test::add_textured_quad(b);
  nlohmann::json entry = image;
  if (!view_bytes.empty()) entry = {{"bufferView", b.view(view_bytes)}, {"mimeType", "image/png"}};
  b.add("images", entry);
  b.add("samplers", {{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9987}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  b.add("materials", test::textured_material(0, {0.5, 1.0, 1.0, 1.0}));
  b.primitive(mesh)["material"] = 0;
  const int node = b.node({{"mesh", mesh}});
  if (glb) return load_mesh(test::write_bytes(dir / "quad.glb", b.glb({node})));
  return load_mesh(test::write_text(dir / "quad.gltf", b.text({node})));
}

void expect_checkerboard_material(const LoadedMesh& loaded) {
  const Mesh& mesh = loaded.mesh;
  ASSERT_EQ(mesh.materials.size(), 1u);
  ASSERT_EQ(mesh.textures.size(), 1u);
  EXPECT_EQ(loaded.report.textures, 1u);
  const MeshMaterial& m = mesh.materials[0];
  EXPECT_EQ(m.texture, 0);
  EXPECT_EQ(m.base_color, glm::vec4(0.5f, 1.0f, 1.0f, 1.0f));
  EXPECT_EQ(m.wrap_s, TextureWrap::clamp);
  EXPECT_EQ(m.wrap_t, TextureWrap::mirror);
  EXPECT_EQ(m.mag_filter, TextureFilter::nearest);
  EXPECT_EQ(m.min_filter, TextureFilter::linear);
  EXPECT_EQ(mesh.textures[0].image.pixels, test::checkerboard().pixels);
  EXPECT_FALSE(mesh.textures[0].mips.empty());
  ASSERT_EQ(mesh.face_materials, std::vector<int32_t>({0, 0}));
  ASSERT_EQ(mesh.corner_texcoords.size(), 1u);
  ASSERT_EQ(mesh.corner_texcoords[0].size(), 2u);
  // Corner (-1, -1) reads the image's bottom-left, (1, 1) its top-right.
  for (size_t f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = mesh.positions[mesh.triangles[f][k]];
      const glm::vec2 uv = mesh.corner_texcoords[0][f][size_t(k)];
      EXPECT_EQ(uv, glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.y)));
    }
  EXPECT_TRUE(loaded.report.warnings.empty()) << loaded.report.warnings.front();
}

TEST(LoadMaterials, GltfDataUriTexture) {
  expect_checkerboard_material(load_quad_with_image("materials_data_uri", test::data_uri_image(test::checkerboard())));
}

TEST(LoadMaterials, GlbBufferViewTexture) {
  expect_checkerboard_material(
      load_quad_with_image("materials_glb", nullptr, true, encode_png(test::checkerboard())));
}

TEST(LoadMaterials, GltfExternalTextureBesideTheModel) {
  const auto dir = test::output_dir("materials_external");
  std::filesystem::create_directories(dir / "maps");
  write_png(dir / "maps" / "checker board.png", test::checkerboard());
  GltfTestBuilder b;
  const int mesh = test::add_textured_quad(b);
  b.add("images", {{"uri", "maps/checker%20board.png"}});
  b.add("samplers", {{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9987}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  b.add("materials", test::textured_material(0, {0.5, 1.0, 1.0, 1.0}));
  b.primitive(mesh)["material"] = 0;
  expect_checkerboard_material(load_mesh(test::write_text(dir / "quad.gltf", b.text({b.node({{"mesh", mesh}})}))));
}

TEST(LoadMaterials, SeveralMaterialsAndTheTextureTransform) {
  const auto dir = test::output_dir("materials_several");
  GltfTestBuilder b;
  const int mesh = test::add_textured_quad(b, true);
  b.add("images", test::data_uri_image(test::checkerboard()));
  b.add("textures", {{"source", 0}});
  const nlohmann::json transform = {
      {"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"rotation", 0.5}, {"scale", {2, 3}}, {"texCoord", 0}}}};
  b.add("materials", test::textured_material(0, {1, 1, 1, 1}, transform));
  b.add("materials", {{"name", "red"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.1, 0.1, 1.0}}}}});
  b.primitive(mesh, 0)["material"] = 0;
  b.primitive(mesh, 1)["material"] = 1;
  const LoadedMesh loaded = load_mesh(test::write_text(dir / "quad.gltf", b.text({b.node({{"mesh", mesh}})})));
  const Mesh& m = loaded.mesh;
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.face_materials, std::vector<int32_t>({0, 1}));
  EXPECT_EQ(m.materials[0].transform.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(m.materials[0].transform.scale, glm::vec2(2.0f, 3.0f));
  EXPECT_FLOAT_EQ(m.materials[0].transform.rotation, 0.5f);
  EXPECT_EQ(m.materials[1].texture, -1);
  EXPECT_EQ(m.materials[1].name, "red");
  EXPECT_NEAR(m.materials[1].base_color.r, 0.8f, 1e-6f);
  EXPECT_EQ(loaded.report.materials, 2u);
}

TEST(LoadMaterials, VertexColoursStayTheControlChannel) {
  const auto dir = test::output_dir("materials_colours");
  GltfTestBuilder b;
  const int mesh = test::add_textured_quad(b);
  b.primitive(mesh)["attributes"]["COLOR_0"] =
      b.accessor(std::vector<float>{1, 0, 0, 0.5f, 0, 0, 0.25f, 0, 0, 0, 0, 0}, 5126, "VEC3", 3);
  b.add("images", test::data_uri_image(test::checkerboard()));
  b.add("textures", {{"source", 0}});
  b.add("materials", test::textured_material(0));
  b.primitive(mesh)["material"] = 0;
  const LoadedMesh loaded = load_mesh(test::write_text(dir / "quad.gltf", b.text({b.node({{"mesh", mesh}})})));
  EXPECT_TRUE(loaded.report.had_colors);
  EXPECT_EQ(loaded.mesh.colors[1].r, 0.5f);
  EXPECT_EQ(loaded.mesh.textures.size(), 1u);
}

// A texture that cannot be used is a warning naming it; the model loads with the material's factor.
void expect_fallback(const LoadedMesh& loaded, const std::string& reason) {
  ASSERT_EQ(loaded.mesh.materials.size(), 1u);
  EXPECT_EQ(loaded.mesh.materials[0].texture, -1);
  EXPECT_EQ(loaded.mesh.materials[0].base_color, glm::vec4(0.5f, 1.0f, 1.0f, 1.0f));
  EXPECT_TRUE(loaded.mesh.textures.empty());
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_NE(loaded.report.warnings[0].find(reason), std::string::npos) << loaded.report.warnings[0];
  EXPECT_EQ(loaded.report.faces, 2u);
}

TEST(LoadMaterials, MissingTextureIsAWarning) {
  expect_fallback(load_quad_with_image("materials_missing", {{"uri", "nowhere.png"}}), "not found");
}

TEST(LoadMaterials, TextureOutsideTheFolderIsRefused) {
  const auto dir = test::output_dir("materials_escape");
  write_png(dir / "secret.png", test::checkerboard());  // exists, one folder up from the model
  std::filesystem::create_directories(dir / "model");
  GltfTestBuilder b;
  const int mesh = test::add_textured_quad(b);
  b.add("images", {{"uri", "../secret.png"}});
  b.add("textures", {{"source", 0}});
  b.add("materials", test::textured_material(0, {0.5, 1.0, 1.0, 1.0}));
  b.primitive(mesh)["material"] = 0;
  const LoadedMesh loaded =
      load_mesh(test::write_text(dir / "model" / "quad.gltf", b.text({b.node({{"mesh", mesh}})})));
  expect_fallback(loaded, "..");
  // Absolute paths too.
  GltfTestBuilder a;
  const int quad = test::add_textured_quad(a);
  a.add("images", {{"uri", (dir / "secret.png").string()}});
  a.add("textures", {{"source", 0}});
  a.add("materials", test::textured_material(0, {0.5, 1.0, 1.0, 1.0}));
  a.primitive(quad)["material"] = 0;
  expect_fallback(load_mesh(test::write_text(dir / "model" / "abs.gltf", a.text({a.node({{"mesh", quad}})}))),
                  "absolute");
}

TEST(LoadMaterials, UndecodableTextureIsAWarning) {
  const std::vector<uint8_t> garbage(64, 7);
  expect_fallback(load_quad_with_image("materials_garbage", nullptr, true, garbage), "image 0");
}

}  // namespace
}  // namespace relievo

namespace relievo {
namespace {

// The quad [-1, 1]² as OBJ: vt with OBJ's bottom-left origin, two faces with two materials.
std::string quad_obj(const std::string& library) {
  return "mtllib " + library +
         "\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
         "usemtl checker\nf 1/1 2/2 3/3\nusemtl plain\nf 1/1 3/3 4/4\n";
}

TEST(LoadMaterials, ObjMtlKdAndMapKdWithTheVFlipped) {
  const auto dir = test::output_dir("materials_obj");
  std::filesystem::create_directories(dir / "maps");
  write_png(dir / "maps" / "checker board.png", test::checkerboard());
  test::write_text(dir / "quad materials.mtl",
                   "newmtl checker\nKd 1 1 1\nmap_Kd -s 1 1 1 -bm 0.5 maps/checker board.png\n"
                   "newmtl plain\nKd 0.8 0.1 0.1\n");
  const LoadedMesh loaded = load_mesh(test::write_text(dir / "quad.obj", quad_obj("quad materials.mtl")));
  const Mesh& m = loaded.mesh;
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].name, "checker");
  ASSERT_EQ(m.materials[0].texture, 0);
  EXPECT_EQ(m.materials[1].texture, -1);
  EXPECT_NEAR(m.materials[1].base_color.r, 0.8f, 1e-6f);
  EXPECT_EQ(m.face_materials, std::vector<int32_t>({0, 1}));
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].image.pixels, test::checkerboard().pixels);
  ASSERT_EQ(m.corner_texcoords.size(), 1u);
  for (size_t f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = m.positions[m.triangles[f][k]];
      EXPECT_EQ(m.corner_texcoords[0][f][size_t(k)], glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.y)));
    }
  // The skipped map options are one warning.
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_NE(loaded.report.warnings[0].find("-s, -bm"), std::string::npos) << loaded.report.warnings[0];
}

TEST(LoadMaterials, ObjMissingLibraryAndTextureAreWarnings) {
  const auto dir = test::output_dir("materials_obj_missing");
  const LoadedMesh no_library = load_mesh(test::write_text(dir / "a.obj", quad_obj("nowhere.mtl")));
  EXPECT_TRUE(no_library.mesh.materials.empty());
  EXPECT_FALSE(no_library.report.warnings.empty());
  test::write_text(dir / "b.mtl", "newmtl checker\nKd 0.5 0.5 0.5\nmap_Kd ../escape.png\nnewmtl plain\n");
  const LoadedMesh refused = load_mesh(test::write_text(dir / "b.obj", quad_obj("b.mtl")));
  ASSERT_EQ(refused.mesh.materials.size(), 2u);
  EXPECT_EQ(refused.mesh.materials[0].texture, -1);
  EXPECT_EQ(refused.mesh.materials[0].base_color, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  ASSERT_EQ(refused.report.warnings.size(), 1u);
  EXPECT_NE(refused.report.warnings[0].find(".."), std::string::npos);
}

}  // namespace
}  // namespace relievo

namespace relievo {
namespace {

TEST(LoadMaterials, PlyTextureFileAndVertexTexcoords) {
  const auto dir = test::output_dir("materials_ply");
  write_png(dir / "checker board.png", test::checkerboard());
  const std::string header =
      "ply\nformat ascii 1.0\ncomment TextureFile checker board.png\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nproperty float s\nproperty float t\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const LoadedMesh loaded = load_mesh(test::write_text(
      dir / "quad.ply", header + "-1 -1 0 0 0\n1 -1 0 1 0\n1 1 0 1 1\n-1 1 0 0 1\n3 0 1 2\n3 0 2 3\n"));
  const Mesh& m = loaded.mesh;
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].texture, 0);
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.face_materials, std::vector<int32_t>({0, 0}));
  ASSERT_EQ(m.corner_texcoords.size(), 1u);
  for (size_t f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = m.positions[m.triangles[f][k]];
      EXPECT_EQ(m.corner_texcoords[0][f][size_t(k)], glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.y)));
    }
  EXPECT_TRUE(loaded.report.warnings.empty());
}

}  // namespace
}  // namespace relievo
