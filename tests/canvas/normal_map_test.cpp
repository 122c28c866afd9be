// Normal maps bend the canvas normals: a quad facing the camera whose map tilts the left half toward +u
// (the image's right) and the right half toward the image's up shows those tilts in view space, and
// the canvas light follows them; a map loaded from a glTF file is a data texture (no sRGB decode).
#include "canvas/normal_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "canvas/render_canvas.h"
#include "mesh/load.h"
#include "mesh/mesh_test_files.h"
#include "mesh/textured_gltf.h"
#include "texture_helpers.h"

namespace relievo {
namespace {

// The 8-bit encoding of unit tangent-space normal n: (n + 1) / 2.
glm::u8vec4 encoded(glm::vec3 n) {
  const glm::vec3 c = glm::round((n + 1.0f) * 0.5f * 255.0f);
  return {uint8_t(c.x), uint8_t(c.y), uint8_t(c.z), 255};
}

const glm::vec3 kTiltU{0.6f, 0.0f, 0.8f}, kTiltUp{0.0f, 0.6f, 0.8f};

// Left half of the image tilted toward +u, right half toward the image's up.
Image<glm::u8vec4> two_tilts(int size) {
  Image<glm::u8vec4> image(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) image(x, y) = encoded(x < size / 2 ? kTiltU : kTiltUp);
  return image;
}

Mesh normal_mapped_quad(float scale = 1.0f) {
  Mesh quad = test::make_textured_quad(Image<glm::u8vec4>(2, 2, glm::u8vec4(200, 200, 200, 255)));
  MeshTexture map{"normals", two_tilts(64), {}};
  map.color = false;
  quad.textures.push_back(std::move(map));
  quad.materials[0].normal_map.texture = 1;
  quad.materials[0].normal_map.scale = scale;
  return quad;
}

CanvasParams front_view(int size) {
  Camera camera;
  camera.eye = {0, 0, 4};
  camera.width = camera.height = size;
  CanvasParams params;
  params.camera = camera;
  return params;
}

glm::vec3 normal_at(const CanvasResult& result, glm::vec3 p) {
  const glm::vec3 pixel = result.camera.project(p);
  return result.canvas.normal(int(pixel.x), int(pixel.y));
}

TEST(NormalMap, BendsTheNormalsAlongUAndTheImagesUp) {
  const Mesh quad = normal_mapped_quad();
  ASSERT_TRUE(has_normal_maps(quad));
  const CanvasResult result = render_canvas(quad, front_view(128));
  for (float y : {-0.5f, 0.5f}) {
    // The quad's x runs along u, its y toward decreasing v (the image's up): view space faces +z.
    const glm::vec3 left = normal_at(result, {-0.5f, y, 0.0f}), right = normal_at(result, {0.5f, y, 0.0f});
    EXPECT_NEAR(left.x, kTiltU.x, 0.01f);
    EXPECT_NEAR(left.y, 0.0f, 0.01f);
    EXPECT_NEAR(left.z, kTiltU.z, 0.01f);
    EXPECT_NEAR(right.x, 0.0f, 0.01f);
    EXPECT_NEAR(right.y, kTiltUp.y, 0.01f);
    EXPECT_NEAR(glm::length(right), 1.0f, 1e-4f);
  }
  // Without the map the quad faces the camera.
  Mesh plain = quad;
  plain.materials[0].normal_map.texture = -1;
  EXPECT_FALSE(has_normal_maps(plain));
  const glm::vec3 flat = normal_at(render_canvas(plain, front_view(128)), {-0.5f, 0.5f, 0.0f});
  EXPECT_NEAR(flat.z, 1.0f, 1e-5f);
}

TEST(NormalMap, ScaleWeighsTheTiltAndTheLightFollows) {
  const CanvasResult full = render_canvas(normal_mapped_quad(1.0f), front_view(96));
  const CanvasResult half = render_canvas(normal_mapped_quad(0.5f), front_view(96));
  const glm::vec3 a = normal_at(full, {-0.5f, 0.0f, 0.0f}), b = normal_at(half, {-0.5f, 0.0f, 0.0f});
  EXPECT_NEAR(b.x / b.z, 0.5f * a.x / a.z, 0.01f);  // glTF: x and y scaled before normalising
  // A light far to the right: the surface tilted toward +x faces it more than one tilted less.
  CanvasParams lit = front_view(96);
  lit.light_position = glm::vec3(100.0f, 0.0f, 4.0f);
  lit.directional_light = false;
  const glm::vec3 p(-0.5f, 0.0f, 0.0f);
  const glm::vec3 pixel = full.camera.project(p);
  const float tilted = render_canvas(normal_mapped_quad(1.0f), lit).canvas.shade(int(pixel.x), int(pixel.y)).x;
  const float less = render_canvas(normal_mapped_quad(0.2f), lit).canvas.shade(int(pixel.x), int(pixel.y)).x;
  EXPECT_GT(tilted, less + 0.1f);
}

TEST(NormalMap, GltfNormalTextureLoadsAsDataAndBendsTheCanvas) {
  const auto dir = test::output_dir("normal_map_gltf");
  test::GltfTestBuilder b;
  const int mesh = test::add_textured_quad(b);
  b.add("images", test::data_uri_image(two_tilts(32)));
  b.add("textures", {{"source", 0}});
  b.add("materials", {{"name", "bumpy"}, {"normalTexture", {{"index", 0}, {"scale", 1.0}}}});
  b.add("materials", {{"name", "broken"}, {"normalTexture", {{"index", 7}}}});
  b.primitive(mesh)["material"] = 0;
  const LoadedMesh loaded = load_mesh(test::write_text(dir / "quad.gltf", b.text({b.node({{"mesh", mesh}})})));
  ASSERT_EQ(loaded.mesh.textures.size(), 1u);
  EXPECT_FALSE(loaded.mesh.textures[0].color);
  ASSERT_EQ(loaded.mesh.materials.size(), 2u);
  EXPECT_EQ(loaded.mesh.materials[0].normal_map.texture, 0);
  EXPECT_EQ(loaded.mesh.materials[1].normal_map.texture, -1);
  bool warned = false;
  for (const std::string& w : loaded.report.warnings) warned |= w.find("material 'broken' refers to missing texture 7") != std::string::npos;
  EXPECT_TRUE(warned);
  // Data texels decode as value / 255: the flat half's z stays 255 → 1, not the sRGB curve's value.
  EXPECT_NEAR(loaded.mesh.textures[0].linear_levels[0](0, 0).x, float(encoded(kTiltU).x) / 255.0f, 1e-6f);
  const glm::vec3 left = normal_at(render_canvas(loaded.mesh, front_view(96)), {-0.5f, 0.5f, 0.0f});
  EXPECT_NEAR(left.x, kTiltU.x, 0.02f);
}

}  // namespace
}  // namespace relievo
