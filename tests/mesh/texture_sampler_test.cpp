// The sampler's linear levels and its four-at-a-time form: a colour must not depend on which samples
// share its group of lanes, nor on whether the texture brought its own linear levels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/rng.h"
#include "mesh/texture.h"
#include "texture_helpers.h"

namespace relievo {
namespace {

bool same_bits(glm::vec4 a, glm::vec4 b) {
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

// Points and footprints that reach every branch: coordinates well outside [0, 1], exact texel edges,
// signed zeros, NaN, ±∞ and 1e30; footprints from none (magnified) to wider than the texture.
struct SamplePoints {
  std::vector<float> u, v, du_dx, dv_dx, du_dy, dv_dy;
  TexcoordSpan span() const {
    return {u.size(), u.data(), v.data(), du_dx.data(), dv_dx.data(), du_dy.data(), dv_dy.data()};
  }
  void add(float pu, float pv, float ux, float vx, float uy, float vy) {
    u.push_back(pu);
    v.push_back(pv);
    du_dx.push_back(ux);
    dv_dx.push_back(vx);
    du_dy.push_back(uy);
    dv_dy.push_back(vy);
  }
};

SamplePoints varied_points() {
  SamplePoints points;
  Rng rng(7, 1);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float specials[] = {0.0f,  -0.0f,  1.0f, -1.0f, 0.5f, 2.0f,
                            1e30f, -1e30f, inf,  -inf,  nan,  1.0f / 64.0f};
  for (float s : specials) {
    points.add(s, 0.3f, 0.0f, 0.0f, 0.0f, 0.0f);
    points.add(0.6f, s, 0.02f, 0.0f, 0.0f, 0.02f);
    points.add(s, s, 0.0f, 0.1f, 0.1f, 0.0f);
  }
  for (int k = 0; k < 67; ++k) {  // 103 points in all: the last group of four is partial
    const float scale = std::pow(2.0f, rng.uniform(-9.0f, 1.0f));
    points.add(rng.uniform(-3.0f, 3.0f), rng.uniform(-3.0f, 3.0f), scale * rng.uniform(-1.0f, 1.0f),
               scale * rng.uniform(-1.0f, 1.0f), scale * rng.uniform(-1.0f, 1.0f),
               scale * rng.uniform(-1.0f, 1.0f));
  }
  return points;
}

MeshTexture built(const Image<glm::u8vec4>& image) {
  MeshTexture texture{"test", image, {}};
  build_mips(&texture);
  return texture;
}

TEST(TextureSampler, LinearLevelsAreTheImageAndMipsDecoded) {
  const MeshTexture t = built(test::checkerboard(3, 5));  // 15 × 15: odd sides all the way down
  ASSERT_EQ(t.linear_levels.size(), t.mips.size() + 1);
  for (size_t level = 0; level < t.linear_levels.size(); ++level) {
    const Image<glm::u8vec4>& encoded = level == 0 ? t.image : t.mips[level - 1];
    const Image<glm::vec4>& linear = t.linear_levels[level];
    ASSERT_EQ(linear.width, encoded.width);
    ASSERT_EQ(linear.height, encoded.height);
    for (size_t i = 0; i < encoded.pixels.size(); ++i) {
      const glm::u8vec4 c = encoded.pixels[i];
      const glm::vec4 expected(srgb8_to_linear(c.r), srgb8_to_linear(c.g), srgb8_to_linear(c.b),
                               float(c.a) / 255.0f);
      ASSERT_TRUE(same_bits(linear.pixels[i], expected)) << "level " << level << " texel " << i;
    }
  }
  EXPECT_EQ(linear_chain(t).size(), t.linear_levels.size());
  MeshTexture empty{"empty", {}, {}};
  build_mips(&empty);
  EXPECT_TRUE(empty.linear_levels.empty());
  EXPECT_THROW(TextureSampler(empty, MeshMaterial{}), InputError);
}

TEST(TextureSampler, SpanGivesTheColoursOfOneAtATime) {
  const MeshTexture t = built(test::checkerboard(4, 13));  // 52², non-power-of-two levels
  const SamplePoints points = varied_points();
  for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp, TextureWrap::mirror})
    for (TextureFilter mag : {TextureFilter::linear, TextureFilter::nearest})
      for (TextureFilter min : {TextureFilter::linear, TextureFilter::nearest}) {
        MeshMaterial m;
        m.wrap_s = wrap;
        m.wrap_t = wrap == TextureWrap::mirror ? TextureWrap::repeat : TextureWrap::mirror;
        m.mag_filter = mag;
        m.min_filter = min;
        m.transform = {{0.25f, -0.5f}, 0.3f, {1.5f, 0.75f}};
        const TextureSampler sampler(t, m);
        std::vector<glm::vec4> together(points.u.size());
        sampler.sample(points.span(), together.data());
        for (size_t i = 0; i < points.u.size(); ++i) {
          const glm::vec4 alone =
              sampler.sample({points.u[i], points.v[i]}, {points.du_dx[i], points.dv_dx[i]},
                             {points.du_dy[i], points.dv_dy[i]});
          ASSERT_TRUE(same_bits(together[i], alone)) << "point " << i << ", wrap " << int(wrap);
          for (int c = 0; c < 4; ++c) {
            EXPECT_TRUE(std::isfinite(alone[c]));
            EXPECT_GE(alone[c], 0.0f);
            EXPECT_LE(alone[c], 1.0f);
          }
        }
      }
}

TEST(TextureSampler, OwnLevelsMatchTheTexturesLevels) {
  const Image<glm::u8vec4> image = test::checkerboard(4, 9);
  const MeshTexture with_levels = built(image);
  MeshTexture bare{"bare", image, {}};  // no build_mips: the sampler decodes a chain of its own
  const TextureSampler a(with_levels, MeshMaterial{}), b(bare, MeshMaterial{});
  const SamplePoints points = varied_points();
  std::vector<glm::vec4> from_texture(points.u.size()), own(points.u.size());
  a.sample(points.span(), from_texture.data());
  b.sample(points.span(), own.data());
  for (size_t i = 0; i < points.u.size(); ++i)
    EXPECT_TRUE(same_bits(from_texture[i], own[i])) << "point " << i;
}

}  // namespace
}  // namespace relievo
