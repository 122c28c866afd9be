#include "render/preview.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/parallel.h"
#include "core/report.h"
#include "core/srgb.h"
#include "render/shadow_march.h"

namespace relievo {

Preview render_preview(const ReliefMaps& maps, const Material& material, const PreviewParams& params) {
  Stopwatch clock;
  if (maps.height.empty() || maps.normal.width != maps.height.width ||
      maps.albedo.width != maps.height.width || maps.normal.height != maps.height.height ||
      maps.albedo.height != maps.height.height)
    throw InputError("preview", "empty or mis-sized relief maps");
  if (params.shadow_max < 1) throw InputError("preview", "shadow_max must be at least 1");
  if (!std::isfinite(params.light_size) || params.light_size < 0.0f)
    throw InputError("preview", "light_size must be a finite number >= 0");
  const int w = maps.height.width, h = maps.height.height;

  // The decoded heights (what a float height texture holds) and the sRGB decoding table.
  Image<float> heights(w, h);
  float top = 0.0f;
  for (size_t k = 0; k < heights.pixels.size(); ++k) {
    heights.pixels[k] = float(maps.height.pixels[k]) / 65535.0f * maps.height_scale;
    top = std::max(top, heights.pixels[k]);
  }
  std::array<float, 256> decode{};
  for (int v = 0; v < 256; ++v) decode[size_t(v)] = srgb_decode(float(v) / 255.0f);

  const float cell = maps.cell, aspect = maps.aspect;
  const ShadowMarcher marcher(heights, cell, aspect, top, params.self_shadowing ? params.light_size : 0.0f);
  const glm::vec3 view(0.0f, 0.0f, 1.0f);

  Preview preview;
  preview.image = Image<Rgb8>(w, h);
  std::vector<size_t> shadowed(size_t(h), 0);
  parallel_for(size_t(h), 0, [&](size_t row) {
    const int j = int(row);
    for (int i = 0; i < w; ++i) {
      const glm::vec3 p((float(i) + 0.5f) * cell, aspect - (float(j) + 0.5f) * cell, heights(i, j));
      const Rgb8 encoded_normal = maps.normal(i, j);
      const glm::vec3 n = glm::normalize(glm::vec3(encoded_normal) / 255.0f * 2.0f - 1.0f);
      const Rgb8 a = maps.albedo(i, j);
      const glm::vec3 albedo(decode[a.r], decode[a.g], decode[a.b]);
      const glm::vec3 l = glm::normalize(params.light - p);
      float lit = 1.0f;
      if (params.self_shadowing && glm::dot(n, l) > 0.0f) {
        lit = marcher.visibility(p, params.light, params.shadow_max);
        if (lit == 0.0f) ++shadowed[row];
      }
      preview.image(i, j) = to_srgb8(shade_point(albedo, n, l, view, lit, material));
    }
  });
  for (size_t s : shadowed) preview.report.shadowed_pixels += s;
  preview.report.ms = clock.elapsed_ms();
  return preview;
}

glm::vec3 light_from_offset(glm::vec3 offset, float aspect) {
  return glm::vec3(0.5f, 0.5f * aspect, 0.0f) + offset;
}

std::vector<glm::vec3> turntable_lights(glm::vec3 light, float aspect, int frames) {
  std::vector<glm::vec3> lights;
  if (frames <= 0) return lights;
  const glm::vec2 centre(0.5f, 0.5f * aspect);
  glm::vec2 offset = glm::vec2(light) - centre;
  const bool overhead = glm::length(offset) < 1e-6f;
  if (overhead) offset = {0.5f, 0.0f};
  const float radius = glm::length(offset), start = std::atan2(offset.y, offset.x);
  for (int k = 0; k < frames; ++k) {
    if (k == 0 && !overhead) {
      lights.push_back(light);  // exactly the given light, free of rounding
      continue;
    }
    const float angle = start + 2.0f * std::numbers::pi_v<float> * float(k) / float(frames);
    lights.push_back({centre + radius * glm::vec2(std::cos(angle), std::sin(angle)), light.z});
  }
  return lights;
}

}  // namespace relievo
