// The canvas's albedo from materials and textures: texture colours reproduced cell by cell, per-face
// materials, mip selection on textures far finer than the canvas, perspective-correct coordinates, the
// albedo rule (auto / texture / vertex / base) and the target layer.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "canvas/appearance.h"
#include "canvas/render_canvas.h"
#include "helpers.h"
#include "mesh/load.h"
#include "mesh/texture.h"
#include "mesh/mesh_test_files.h"
#include "mesh/textured_gltf.h"
#include "texture_helpers.h"

namespace relievo {
namespace {

using test::cell_color;
using test::srgb_encoded;

Camera front_camera(int size, float distance = 4.0f) {
  Camera camera;
  camera.eye = {0, 0, distance};
  camera.width = camera.height = size;
  return camera;
}

// The pixel showing model point p.
glm::ivec2 pixel_of(const CanvasResult& result, glm::vec3 p) {
  const glm::vec3 pixel = result.camera.project(p);
  return {int(std::floor(pixel.x)), int(std::floor(pixel.y))};
}

// Largest difference, in sRGB 8-bit steps, between a linear canvas colour and an sRGB texel.
float srgb_error(glm::vec3 linear, glm::u8vec4 expected) {
  float error = 0.0f;
  for (int k = 0; k < 3; ++k) error = std::max(error, std::abs(srgb_encoded(linear[k]) - float(expected[k])));
  return error;
}

// Checks the colour at the centre of every cell of a 4 × 4 checkerboard quad of half-size h; cells are
// counted from the image's top-left, which the quad shows at its top-left (-h, +h).
void expect_cells(const CanvasResult& result, float h, const std::function<glm::u8vec4(int, int)>& expected) {
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const glm::vec3 centre(-h + (float(i) + 0.5f) * h / 2.0f, h - (float(j) + 0.5f) * h / 2.0f, 0.0f);
      const glm::ivec2 p = pixel_of(result, centre);
      ASSERT_TRUE(result.canvas.covered(p.x, p.y)) << i << "," << j;
      EXPECT_LE(srgb_error(result.canvas.albedo(p.x, p.y), expected(i, j)), 2.0f) << "cell " << i << "," << j;
    }
}

TEST(Appearance, EveryCheckerCellShowsItsTextureColour) {
  const Mesh quad = test::make_textured_quad(test::checkerboard());
  CanvasParams params;
  params.camera = front_camera(128);
  const CanvasResult result = render_canvas(quad, params);
  expect_cells(result, 1.0f, cell_color);
  EXPECT_GE(result.report.appearance_ms, 0.0);
}

TEST(Appearance, FactorMultipliesTheTextureAndFacesKeepTheirOwnMaterials) {
  Mesh quad = test::make_textured_quad(test::checkerboard());
  MeshMaterial plain;
  plain.base_color = {0.25f, 0.5f, 1.0f, 1.0f};
  quad.materials[0].base_color = {0.5f, 1.0f, 1.0f, 1.0f};
  quad.materials.push_back(plain);
  quad.face_materials = {0, 1};  // face 1 (upper-left half: (-h,-h), (h,h), (-h,h)) is untextured
  CanvasParams params;
  params.camera = front_camera(128);
  const CanvasResult result = render_canvas(quad, params);
  // A cell fully in face 0 (below the diagonal) and one fully in face 1 (above it).
  const glm::ivec2 lower = pixel_of(result, {0.75f, -0.75f, 0.0f}), upper = pixel_of(result, {-0.75f, 0.75f, 0.0f});
  glm::u8vec4 expected = cell_color(3, 3);
  const glm::vec3 albedo = result.canvas.albedo(lower.x, lower.y);
  EXPECT_NEAR(albedo.r, 0.5f * srgb8_to_linear(expected.r), 2e-3f);
  EXPECT_NEAR(albedo.g, srgb8_to_linear(expected.g), 2e-3f);
  EXPECT_EQ(result.canvas.albedo(upper.x, upper.y), glm::vec3(0.25f, 0.5f, 1.0f));
}

TEST(Appearance, FineTextureSeenSmallGivesItsAverageColour) {
  // 512 texels across about 40 pixels: plain bilinear sampling would alias to black or white.
  const Mesh quad = test::make_textured_quad(test::fine_checkerboard(512), 0.5f);
  CanvasParams params;
  params.camera = front_camera(96, 6.0f);
  const CanvasResult result = render_canvas(quad, params);
  const float mean_srgb = srgb_encoded(0.5f);
  size_t checked = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      if (!result.canvas.covered(x, y) || result.canvas.silhouette(x, y)) continue;
      const glm::vec3 c = result.canvas.albedo(x, y);
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(srgb_encoded(c[k]), mean_srgb, 2.0f) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 400u);
}

TEST(Appearance, CoordinatesArePerspectiveCorrect) {
  // The quad tilted 60° away: cell centres, projected, must still land on their cells' colours; affine
  // interpolation would shift the far cells by about a cell.
  Mesh quad = test::make_textured_quad(test::checkerboard());
  const float angle = glm::radians(60.0f);
  for (glm::vec3& p : quad.positions) p = {p.x, p.y * std::cos(angle), -p.y * std::sin(angle)};
  quad.normals.assign(4, glm::normalize(glm::vec3(0.0f, std::sin(angle), std::cos(angle))));
  CanvasParams params;
  params.camera = front_camera(256, 4.0f);
  const CanvasResult result = render_canvas(quad, params);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const float y = 1.0f - (float(j) + 0.5f) * 0.5f;
      const glm::vec3 centre(-1.0f + (float(i) + 0.5f) * 0.5f, y * std::cos(angle), -y * std::sin(angle));
      const glm::ivec2 p = pixel_of(result, centre);
      ASSERT_TRUE(result.canvas.object_id.contains(p.x, p.y) && result.canvas.covered(p.x, p.y));
      EXPECT_LE(srgb_error(result.canvas.albedo(p.x, p.y), cell_color(i, j)), 2.0f) << i << "," << j;
    }
}

TEST(Appearance, AlbedoRuleChoosesTextureFactorVertexOrBase) {
  Mesh quad = test::make_textured_quad(test::checkerboard());
  quad.colors.assign(4, glm::vec4(0.9f, 0.1f, 0.1f, 1.0f));  // detail paint, not colour
  MeshMaterial plain;
  plain.base_color = {0.25f, 0.5f, 1.0f, 1.0f};
  quad.materials.push_back(plain);
  quad.face_materials = {0, 1};
  CanvasParams params;
  params.camera = front_camera(128);
  params.base_color = {0.3f, 0.3f, 0.3f};
  const auto albedo_at = [&](AlbedoSource source, glm::vec3 p) {
    params.albedo_source = source;
    const CanvasResult result = render_canvas(quad, params);
    const glm::ivec2 pixel = pixel_of(result, p);
    EXPECT_NEAR(result.canvas.detail(pixel.x, pixel.y), 0.9f, 1e-5f);  // red stays the control channel
    return result.canvas.albedo(pixel.x, pixel.y);
  };
  const glm::vec3 textured(0.75f, -0.75f, 0.0f), untextured(-0.75f, 0.75f, 0.0f);
  EXPECT_LE(srgb_error(albedo_at(AlbedoSource::automatic, textured), cell_color(3, 3)), 2.0f);
  EXPECT_EQ(albedo_at(AlbedoSource::automatic, untextured), glm::vec3(0.25f, 0.5f, 1.0f));
  EXPECT_LE(srgb_error(albedo_at(AlbedoSource::texture, textured), cell_color(3, 3)), 2.0f);
  EXPECT_EQ(albedo_at(AlbedoSource::texture, untextured), glm::vec3(0.3f));
  EXPECT_NEAR(albedo_at(AlbedoSource::vertex, textured).r, 0.9f, 1e-5f);
  EXPECT_EQ(albedo_at(AlbedoSource::base, textured), glm::vec3(0.3f));
  // A model without materials: auto gives the base colour, never the vertex colours.
  Mesh painted = test::make_quad();
  painted.colors.assign(4, glm::vec4(0.9f, 0.1f, 0.1f, 1.0f));
  params.albedo_source = AlbedoSource::automatic;
  const CanvasResult plain_result = render_canvas(painted, params);
  EXPECT_EQ(plain_result.canvas.albedo(64, 64), glm::vec3(0.3f));
}

TEST(Appearance, TargetIsAlbedoTimesTheCanvasLight) {
  const Mesh quad = test::make_textured_quad(test::checkerboard());
  CanvasParams params;
  params.camera = front_camera(64);
  const CanvasResult result = render_canvas(quad, params);
  const Canvas& c = result.canvas;
  size_t covered = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (!c.covered(x, y)) {
        EXPECT_EQ(c.target(x, y), glm::vec3(0.0f));
        continue;
      }
      ++covered;
      const float light = c.shade(x, y).r;
      EXPECT_EQ(c.shade(x, y), glm::vec3(light));
      EXPECT_GE(light, params.ambient - 1e-6f);
      EXPECT_LE(light, params.ambient + params.diffuse + 1e-6f);
      EXPECT_EQ(c.target(x, y), c.albedo(x, y) * light);
    }
  EXPECT_GT(covered, 1000u);
}

}  // namespace
}  // namespace relievo

namespace relievo {
namespace {

// The checkerboard quad as glTF and as OBJ (with OBJ's flipped v and per-face materials): the painted
// albedo shows every cell's colour.
TEST(Appearance, LoadedGltfAndObjQuadsShowEveryCell) {
  const auto dir = test::output_dir("appearance_loaded");
  write_png(dir / "checker.png", test::checkerboard());
  test::GltfTestBuilder b;
  const int mesh = test::add_textured_quad(b, true);
  b.add("images", {{"uri", "checker.png"}});
  b.add("textures", {{"source", 0}});
  b.add("materials", test::textured_material(0));
  b.add("materials", test::textured_material(0));
  b.primitive(mesh, 0)["material"] = 0;
  b.primitive(mesh, 1)["material"] = 1;
  test::write_text(dir / "quad.gltf", b.text({b.node({{"mesh", mesh}})}));
  test::write_text(dir / "quad.mtl", "newmtl a\nKd 1 1 1\nmap_Kd checker.png\nnewmtl b\nKd 1 1 1\nmap_Kd checker.png\n");
  test::write_text(dir / "quad.obj",
                   "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                   "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 3/3 4/4\n");
  for (const char* name : {"quad.gltf", "quad.obj"}) {
    const LoadedMesh loaded = load_mesh(dir / name);
    ASSERT_EQ(loaded.mesh.materials.size(), 2u) << name;
    EXPECT_EQ(loaded.mesh.face_materials, std::vector<int32_t>({0, 1})) << name;
    CanvasParams params;
    params.camera = front_camera(128);
    SCOPED_TRACE(name);
    expect_cells(render_canvas(loaded.mesh, params), 1.0f, cell_color);
  }
}

}  // namespace
}  // namespace relievo
