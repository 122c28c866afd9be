// The relief shadow pass on the GPU (EGL surfaceless, Mesa llvmpipe without a GPU), read back texel by
// texel: with its skipping it equals the march of every sample, and both equal the CPU preview's march
// (render/shadow_march.h) for a point light and for lights of size.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/error.h"
#include "core/rng.h"
#include "render/preview.h"
#include "render/shadow_march.h"
#include "view/egl_context.h"
#include "view/relief_renderer.h"
#include "view/shader_source.h"

namespace relievo::view {
namespace {

// Odd sides, so that the low-pass levels (⌈w / 2⌉) reach past the map and the GL layout must pad them.
constexpr int kWidth = 251, kHeight = 163;
constexpr Rgba8 kNormal{128, 128, 255, 255};  // straight up, as 8 bits encode it

/// A smooth dome and a tall narrow one, with stroke-like bumps of random heights on both; normals all up
/// (nearly every texel faces the light, so nearly every texel is marched).
ReliefImages bumpy_domes() {
  ReliefImages images;
  images.height = Image<float>(kWidth, kHeight, 0.0f);
  const auto dome = [&](float cx, float cy, float radius, float height) {
    for (int j = 0; j < kHeight; ++j)
      for (int i = 0; i < kWidth; ++i) {
        const float r = std::hypot(float(i) - cx, float(j) - cy) / radius;
        if (r < 1.0f) images.height(i, j) = std::max(images.height(i, j), height * std::sqrt(1.0f - r * r));
      }
  };
  dome(80.0f, 80.0f, 50.0f, 0.12f);
  dome(185.0f, 70.0f, 22.0f, 0.16f);
  Rng rng(11, 2);
  for (int n = 0; n < 300; ++n) {
    const int x = int(rng.below(uint32_t(kWidth))), y = int(rng.below(uint32_t(kHeight)));
    if (images.height(x, y) <= 0.0f) continue;
    const float lift = rng.uniform(0.01f, 0.04f);
    for (int j = std::max(y - 3, 0); j <= std::min(y + 3, kHeight - 1); ++j)
      for (int i = std::max(x - 3, 0); i <= std::min(x + 3, kWidth - 1); ++i)
        if (images.height(i, j) > 0.0f)
          images.height(i, j) += lift * std::exp(-float((i - x) * (i - x) + (j - y) * (j - y)) / 4.0f);
  }
  images.normal = Image<Rgba8>(kWidth, kHeight, kNormal);
  images.albedo = Image<Rgba8>(kWidth, kHeight, Rgba8{200, 200, 200, 255});
  return images;
}

/// A GL context and a relief renderer holding the maps; skips the test where EGL has no context to give.
struct Gpu {
  std::unique_ptr<EglContext> context;
  std::unique_ptr<ReliefRenderer> renderer;
};

Gpu make_gpu(const ReliefImages& images) {
  Gpu gpu;
  try {
    gpu.context = std::make_unique<EglContext>();
  } catch (const GlError&) {
    return gpu;
  }
  gpu.renderer = std::make_unique<ReliefRenderer>(shader_directory());
  gpu.renderer->upload(images);
  return gpu;
}

struct Comparison {
  size_t differing = 0, shadowed = 0;
};

Comparison compare(const Image<float>& a, const Image<float>& b) {
  Comparison c;
  for (size_t k = 0; k < a.pixels.size(); ++k) {
    c.differing += a.pixels[k] != b.pixels[k];
    c.shadowed += a.pixels[k] == 0.0f;
  }
  return c;
}

/// The CPU preview's visibility at every texel centre (render/preview.cpp's march), as the viewer stores it.
Image<float> cpu_visibility(const Image<float>& heights, const ReliefSettings& settings) {
  const float cell = 1.0f / float(kWidth), aspect = float(kHeight) / float(kWidth);
  const float top = *std::max_element(heights.pixels.begin(), heights.pixels.end());
  const ShadowMarcher marcher(heights, cell, aspect, top, settings.light_size);
  Image<float> visibility(kWidth, kHeight);
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
      const glm::vec3 p((float(i) + 0.5f) * cell, aspect - (float(j) + 0.5f) * cell, heights(i, j));
      // A texel facing away from the light is unlit anyway: neither the preview nor the viewer marches it
      // (the viewer stores 1).
      const glm::vec3 n = glm::normalize(glm::vec3(kNormal.r, kNormal.g, kNormal.b) / 255.0f * 2.0f - 1.0f);
      const bool facing = glm::dot(n, glm::normalize(settings.light - p)) > 0.0f;
      visibility(i, j) = facing ? marcher.visibility(p, settings.light, settings.shadow_max) : 1.0f;
    }
  return visibility;
}

TEST(ReliefShadow, SkippingEqualsTheMarchOfEverySampleAndBothEqualTheCpuPreview) {
  const ReliefImages images = bumpy_domes();
  Gpu gpu = make_gpu(images);
  if (!gpu.renderer) GTEST_SKIP() << "no EGL surfaceless context on this machine";
  const float aspect = float(kHeight) / float(kWidth);
  const glm::vec3 offsets[] = {
      {-0.9f, 0.1f, 0.25f}, {0.7f, -0.6f, 0.4f}, {0.2f, 0.9f, 0.15f}, {-0.3f, -0.2f, 1.2f}};
  for (const float light_size : {0.0f, 0.03f, PreviewParams{}.light_size, 0.3f})
    for (const glm::vec3& offset : offsets) {
      ReliefSettings settings;
      settings.light = light_from_offset(offset, aspect);
      settings.light_size = light_size;
      const Image<float> skipped = gpu.renderer->shadow_visibility(settings, true);
      const Image<float> every = gpu.renderer->shadow_visibility(settings, false);
      ASSERT_EQ(skipped.width, kWidth);
      ASSERT_EQ(skipped.height, kHeight);
      const Comparison same = compare(skipped, every);
      EXPECT_EQ(same.differing, 0u) << "light size " << light_size << ", offset " << offset.x << ","
                                    << offset.y;
      // The CPU march lands its samples and weighs its taps in another order of float operations: a texel
      // whose march grazes an occluder within rounding may flip, nothing more.
      const Comparison cpu = compare(every, cpu_visibility(images.height, settings));
      EXPECT_LE(cpu.differing, size_t(kWidth * kHeight / 2000))
          << "light size " << light_size << ", offset " << offset.x << "," << offset.y;
      EXPECT_GT(same.shadowed, size_t(kWidth * kHeight / 200)) << "the domes shadow the canvas";
    }
}

TEST(ReliefShadow, ALightOfSizeSmoothsTheShadowOfBumps) {
  const ReliefImages images = bumpy_domes();
  Gpu gpu = make_gpu(images);
  if (!gpu.renderer) GTEST_SKIP() << "no EGL surfaceless context on this machine";
  ReliefSettings settings;
  settings.light = light_from_offset({-1.5f, 0.0f, 0.35f}, float(kHeight) / float(kWidth));
  settings.light_size = 0.0f;
  const Image<float> point = gpu.renderer->shadow_visibility(settings);
  settings.light_size = PreviewParams{}.light_size;
  const Image<float> soft = gpu.renderer->shadow_visibility(settings);
  // Shadow edges along each row: a bumpy rim under a point light breaks the shadow into more runs.
  const auto edges = [](const Image<float>& v) {
    size_t n = 0;
    for (int j = 0; j < v.height; ++j)
      for (int i = 1; i < v.width; ++i) n += v(i, j) != v(i - 1, j);
    return n;
  };
  EXPECT_LT(edges(soft), edges(point));
  EXPECT_GT(compare(point, soft).differing, 0u);
}

}  // namespace
}  // namespace relievo::view
