// Texture decoding, its limits and path rules, the mip chain, and the sampler's filters, wraps, level
// selection and KHR_texture_transform.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/constants.hpp>

#include "core/png.h"
#include "helpers.h"
#include "mesh/texture.h"
#include "texture_helpers.h"

namespace relievo {
namespace {

using test::cell_color;

glm::vec4 linear_of(glm::u8vec4 c) {
  return {srgb8_to_linear(c.r), srgb8_to_linear(c.g), srgb8_to_linear(c.b), float(c.a) / 255.0f};
}

void expect_color(glm::vec4 actual, glm::vec4 expected, float tolerance = 1e-5f) {
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(actual[k], expected[k], tolerance) << "channel " << k;
}

MeshTexture texture_of(const Image<glm::u8vec4>& image) {
  MeshTexture t{"test", image, {}};
  build_mips(&t);
  return t;
}

TEST(Texture, DecodesPngBytes) {
  const Image<glm::u8vec4> image = test::checkerboard(4, 4);
  const std::vector<uint8_t> png = encode_png(image);
  const DecodedTexture decoded = decode_texture(png.data(), png.size());
  ASSERT_TRUE(decoded.ok()) << decoded.problem;
  EXPECT_EQ(decoded.image.width, 16);
  EXPECT_EQ(decoded.image.pixels, image.pixels);
}

TEST(Texture, GarbageAndHugeImagesAreProblemsNotExceptions) {
  const std::vector<uint8_t> garbage = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_FALSE(decode_texture(garbage.data(), garbage.size()).ok());
  EXPECT_FALSE(decode_texture(nullptr, 0).ok());
  // A PNG whose header claims 20000 × 16 texels is refused before decoding.
  std::vector<uint8_t> png = encode_png(test::checkerboard(4, 4));
  const uint32_t width = 20000;
  for (int k = 0; k < 4; ++k) png[size_t(16 + k)] = uint8_t(width >> (24 - 8 * k));  // IHDR width, big-endian
  const DecodedTexture huge = decode_texture(png.data(), png.size());
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.problem.find("16384"), std::string::npos) << huge.problem;
}

TEST(Texture, ReferencesStayInsideTheModelsFolder) {
  const auto dir = test::output_dir("texture_paths");
  std::filesystem::create_directories(dir / "model" / "maps");
  write_png(dir / "model" / "maps" / "a b.png", test::checkerboard(2, 2));
  write_png(dir / "outside.png", test::checkerboard(2, 2));
  const auto folder = dir / "model";
  EXPECT_EQ(texture_path_problem(folder, "maps/a b.png"), "");
  EXPECT_TRUE(read_texture_file(folder, "maps/a b.png").ok());
  EXPECT_NE(texture_path_problem(folder, "../outside.png").find(".."), std::string::npos);
  EXPECT_NE(texture_path_problem(folder, "maps/../../outside.png"), "");
  EXPECT_NE(texture_path_problem(folder, (dir / "outside.png").string()).find("absolute"), std::string::npos);
  EXPECT_NE(texture_path_problem(folder, "missing.png").find("not found"), std::string::npos);
  EXPECT_NE(texture_path_problem(folder, "maps").find("regular file"), std::string::npos);
  EXPECT_NE(texture_path_problem(folder, "http://example.com/a.png"), "");
  const DecodedTexture refused = read_texture_file(folder, "../outside.png");
  EXPECT_FALSE(refused.ok());
  EXPECT_TRUE(refused.image.empty());
}

TEST(Texture, MipLevelsAverageInLinearLight) {
  const MeshTexture t = texture_of(test::fine_checkerboard(8));
  ASSERT_EQ(t.mips.size(), 3u);  // 4², 2², 1²
  EXPECT_EQ(t.mips[0].width, 4);
  EXPECT_EQ(t.mips[2].width, 1);
  // Black and white average to linear 0.5, i.e. sRGB 188 — not the 128 of averaging encoded values.
  for (const Image<glm::u8vec4>& level : t.mips)
    for (const glm::u8vec4& c : level.pixels) EXPECT_EQ(c, glm::u8vec4(188, 188, 188, 255));
  // Odd sides: 5 × 3 → 2 × 1, every texel counted.
  Image<glm::u8vec4> odd(5, 3, glm::u8vec4(0, 0, 0, 255));
  odd(4, 2) = glm::u8vec4(255);
  const MeshTexture o = texture_of(odd);
  ASSERT_FALSE(o.mips.empty());
  EXPECT_EQ(o.mips[0].width, 2);
  EXPECT_EQ(o.mips[0].height, 1);
  EXPECT_EQ(o.mips[0](0, 0), glm::u8vec4(0, 0, 0, 255));
  EXPECT_GT(o.mips[0](1, 0).r, 0);  // the corner texel joined the last box
}

TEST(Texture, BilinearAndNearestAtTexelCentres) {
  const MeshTexture t = texture_of(test::checkerboard(4, 1));  // 4 × 4, one texel per cell
  MeshMaterial m;
  const TextureSampler linear(t, m);
  m.mag_filter = TextureFilter::nearest;
  const TextureSampler nearest(t, m);
  const glm::vec2 none(0.0f);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const glm::vec2 centre((float(i) + 0.5f) / 4.0f, (float(j) + 0.5f) / 4.0f);
      expect_color(linear.sample(centre, none, none), linear_of(cell_color(i, j)));
      expect_color(nearest.sample(centre + glm::vec2(0.1f), none, none), linear_of(cell_color(i, j)));
    }
  // Halfway between two texel centres: the mean of their linear colours.
  const glm::vec4 mid = linear.sample({0.25f, 0.125f}, none, none);
  expect_color(mid, 0.5f * (linear_of(cell_color(0, 0)) + linear_of(cell_color(1, 0))));
}

TEST(Texture, WrapModes) {
  const MeshTexture t = texture_of(test::checkerboard(4, 1));
  MeshMaterial m;
  m.mag_filter = TextureFilter::nearest;
  const glm::vec2 none(0.0f);
  const TextureSampler repeat(t, m);
  expect_color(repeat.sample({1.125f, 0.125f}, none, none), linear_of(cell_color(0, 0)));
  expect_color(repeat.sample({-0.125f, 0.125f}, none, none), linear_of(cell_color(3, 0)));
  m.wrap_s = TextureWrap::clamp;
  const TextureSampler clamp(t, m);
  expect_color(clamp.sample({1.6f, 0.125f}, none, none), linear_of(cell_color(3, 0)));
  expect_color(clamp.sample({-3.0f, 0.125f}, none, none), linear_of(cell_color(0, 0)));
  m.wrap_s = TextureWrap::mirror;
  const TextureSampler mirror(t, m);
  expect_color(mirror.sample({1.125f, 0.125f}, none, none), linear_of(cell_color(3, 0)));
  expect_color(mirror.sample({-0.125f, 0.125f}, none, none), linear_of(cell_color(0, 0)));
  expect_color(mirror.sample({2.125f, 0.125f}, none, none), linear_of(cell_color(0, 0)));
  // NaN and huge coordinates read a texel instead of failing.
  const glm::vec4 nan = repeat.sample({std::nanf(""), 1e30f}, none, none);
  EXPECT_TRUE(std::isfinite(nan.r));
}

TEST(Texture, LargeFootprintReadsCoarseLevels) {
  const MeshTexture t = texture_of(test::fine_checkerboard(256));
  const TextureSampler sampler(t, MeshMaterial{});
  const glm::vec4 mean = linear_of(glm::u8vec4(188, 188, 188, 255));
  // One pixel covers 8 texels: level 3, uniform grey.
  for (float u : {0.1f, 0.37f, 0.81f}) expect_color(sampler.sample({u, 0.4f}, {8.0f / 256, 0}, {0, 8.0f / 256}), mean, 2e-3f);
  // One pixel per texel: the texels themselves.
  const glm::vec4 texel = sampler.sample({0.5f / 256, 0.5f / 256}, {1.0f / 256, 0}, {0, 1.0f / 256});
  EXPECT_NEAR(texel.r, 0.0f, 1e-6f);
}

TEST(Texture, KhrTextureTransform) {
  const MeshTexture t = texture_of(test::checkerboard(4, 1));
  const glm::vec2 none(0.0f);
  MeshMaterial m;
  m.mag_filter = TextureFilter::nearest;
  m.transform.offset = {0.5f, 0.25f};
  m.transform.scale = {0.5f, 0.5f};
  const TextureSampler shifted(t, m);
  // (0.125, 0.125) → (0.5625, 0.3125): cell (2, 1).
  expect_color(shifted.sample({0.125f, 0.125f}, none, none), linear_of(cell_color(2, 1)));
  // The extension's example: offset (0, 1), rotation π/2, scale ½ reads the lower-left quadrant.
  m.transform = {{0.0f, 1.0f}, glm::half_pi<float>(), {0.5f, 0.5f}};
  const TextureSampler rotated(t, m);
  for (glm::vec2 uv : {glm::vec2(0.1f, 0.1f), glm::vec2(0.9f, 0.1f), glm::vec2(0.1f, 0.9f), glm::vec2(0.9f, 0.9f)}) {
    const glm::vec2 p = rotated.transformed(uv);
    EXPECT_GE(p.x, 0.0f);
    EXPECT_LE(p.x, 0.5f);
    EXPECT_GE(p.y, 0.5f);
    EXPECT_LE(p.y, 1.0f);
  }
  // Rotating by +90° maps u onto -v: (1, 0) → (0, -1) before the offset.
  EXPECT_NEAR(rotated.transformed({1.0f, 0.0f}).y, 1.0f - 0.5f, 1e-6f);
  EXPECT_NEAR(rotated.transformed({1.0f, 0.0f}).x, 0.0f, 1e-6f);
}

}  // namespace
}  // namespace relievo
