#include "canvas/layer_images.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/srgb.h"

namespace relievo {

Image<Rgb8> srgb_image(const Image<glm::vec3>& linear) {
  // Each value is rounded to the nearest multiple of 1/4096 first (NaN to 0); on those grid values
  // to_srgb_unorm8 is the formula's rounding exactly (tests/core/srgb_test.cpp).
  constexpr float kSteps = 4096.0f;
  const auto encode = [&](float v) {
    const int step = int(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * kSteps + 0.5f);
    return to_srgb_unorm8(float(step) / kSteps);
  };
  Image<Rgb8> result(linear.width, linear.height);
  for (size_t i = 0; i < linear.pixels.size(); ++i) {
    const glm::vec3 c = linear.pixels[i];
    result.pixels[i] = Rgb8(encode(c.r), encode(c.g), encode(c.b));
  }
  return result;
}

Image<Rgb8> normal_image(const Canvas& canvas) {
  Image<Rgb8> result(canvas.width, canvas.height, Rgb8(0));
  for (size_t i = 0; i < result.pixels.size(); ++i)
    if (canvas.object_id.pixels[i] != kBackground)
      result.pixels[i] = to_rgb8(0.5f + 0.5f * canvas.normal.pixels[i]);
  return result;
}

Image<uint16_t> depth_image(const Canvas& canvas, float* nearest, float* farthest) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (size_t i = 0; i < canvas.depth.pixels.size(); ++i)
    if (canvas.object_id.pixels[i] != kBackground) {
      lo = std::min(lo, canvas.depth.pixels[i]);
      hi = std::max(hi, canvas.depth.pixels[i]);
    }
  Image<uint16_t> result(canvas.width, canvas.height, uint16_t(0));
  if (!(lo <= hi)) lo = hi = 0.0f;  // nothing covered
  const float range = hi > lo ? hi - lo : 1.0f;
  for (size_t i = 0; i < result.pixels.size(); ++i)
    if (canvas.object_id.pixels[i] != kBackground) {
      const float t = std::clamp((canvas.depth.pixels[i] - lo) / range, 0.0f, 1.0f);
      result.pixels[i] = uint16_t(std::lround(65535.0f - 65534.0f * t));
    }
  *nearest = lo;
  *farthest = hi;
  return result;
}

Image<uint8_t> detail_image(const Canvas& canvas) {
  Image<uint8_t> result(canvas.width, canvas.height, uint8_t(0));
  for (size_t i = 0; i < result.pixels.size(); ++i)
    if (canvas.object_id.pixels[i] != kBackground) result.pixels[i] = to_unorm8(canvas.detail.pixels[i]);
  return result;
}

Image<uint8_t> distance_image(const Canvas& canvas, float* scale) {
  float largest = 0.0f;
  for (size_t i = 0; i < canvas.silhouette_distance.pixels.size(); ++i)
    if (canvas.object_id.pixels[i] != kBackground && std::isfinite(canvas.silhouette_distance.pixels[i]))
      largest = std::max(largest, canvas.silhouette_distance.pixels[i]);
  if (!(largest > 0.0f)) largest = 1.0f;
  Image<uint8_t> result(canvas.width, canvas.height, uint8_t(0));
  for (size_t i = 0; i < result.pixels.size(); ++i)
    result.pixels[i] = to_unorm8(canvas.silhouette_distance.pixels[i] / largest);
  *scale = largest;
  return result;
}

Image<Rgb8> tangent_image(const Canvas& canvas) {
  Image<Rgb8> result(canvas.width, canvas.height, Rgb8(0));
  for (size_t i = 0; i < result.pixels.size(); ++i) {
    const glm::vec2 t = canvas.tangent.pixels[i];
    if (canvas.object_id.pixels[i] != kBackground && t != glm::vec2(0.0f))
      result.pixels[i] = to_rgb8(glm::vec3(0.5f + 0.5f * t.x, 0.5f + 0.5f * t.y, 0.5f));
  }
  return result;
}

}  // namespace relievo
