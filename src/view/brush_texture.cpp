#include "view/brush_texture.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace relievo::view {

Image<Rgba8> brush_texture(int width, int height, uint64_t seed) {
  if (width < 2 || height < 2) throw InputError("brush texture", "needs at least 2x2 texels");
  Rng rng(seed, 0);
  // Each row across the stroke is one bristle band: its own tone and a ragged tail length.
  std::vector<float> tone(static_cast<size_t>(height)), tail(static_cast<size_t>(height));
  for (int j = 0; j < height; ++j) {
    tone[size_t(j)] = rng.uniform(0.8f, 1.0f);
    tail[size_t(j)] = rng.uniform(0.75f, 1.0f);
  }
  Image<Rgba8> image(width, height);
  for (int j = 0; j < height; ++j) {
    const float v = (float(j) + 0.5f) / float(height) * 2.0f - 1.0f;  // -1 .. 1 across
    const float side = std::clamp((1.0f - std::abs(v)) / 0.25f, 0.0f, 1.0f);
    for (int i = 0; i < width; ++i) {
      const float u = (float(i) + 0.5f) / float(width);  // 0 tail .. 1 tip
      const float tip = std::clamp((1.0f - u) / 0.15f, 0.0f, 1.0f);
      const float tail_fade = std::clamp((u - (1.0f - tail[size_t(j)]) * 0.4f) / 0.1f, 0.0f, 1.0f);
      const float alpha = side * tip * tail_fade;
      const uint8_t t = to_unorm8(tone[size_t(j)]);
      image(i, j) = Rgba8(t, t, t, to_unorm8(alpha));
    }
  }
  return image;
}

}  // namespace relievo::view
