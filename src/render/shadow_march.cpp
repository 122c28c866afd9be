#include "render/shadow_march.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace relievo {

ShadowMarcher::ShadowMarcher(const Image<float>& heights, float cell, float aspect, float top)
    : width_(heights.width), height_(heights.height), cell_(cell), aspect_(aspect), top_(top) {
  const int pw = width_ + 3;
  padded_.resize(size_t(pw) * size_t(height_ + 3));
  for (int y = 0; y < height_ + 3; ++y)
    for (int x = 0; x < pw; ++x) padded_[size_t(y) * size_t(pw) + size_t(x)] = heights.clamped(x - 1, y - 1);
  tiles_x_ = (width_ + kTile - 1) / kTile;
  tiles_y_ = (height_ + kTile - 1) / kTile;
  tile_max_.assign(size_t(tiles_x_) * size_t(tiles_y_), 0.0f);
  for (int ty = 0; ty < tiles_y_; ++ty)
    for (int tx = 0; tx < tiles_x_; ++tx) {
      float m = -std::numeric_limits<float>::infinity();
      const int x0 = std::max(tx * kTile - 2, 0), x1 = std::min((tx + 1) * kTile + 1, width_ - 1);
      const int y0 = std::max(ty * kTile - 2, 0), y1 = std::min((ty + 1) * kTile + 1, height_ - 1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) m = std::max(m, heights(x, y));
      tile_max_[size_t(ty) * size_t(tiles_x_) + size_t(tx)] = m;
    }
}

float ShadowMarcher::height_at_texel(glm::vec2 t) const {
  // Beyond half a texel outside the map both taps clamp to the border texel: clamp the position there,
  // then the padded copy needs no per-tap clamping. At the far clamp (fx = width) the second tap has weight
  // zero but is still read: the copy has two border columns and rows on the far side for it.
  const float fx = std::clamp(t.x, -0.5f, float(width_) + 0.5f) - 0.5f;
  const float fy = std::clamp(t.y, -0.5f, float(height_) + 0.5f) - 0.5f;
  const int x0 = int(fx + 1.0f) - 1, y0 = int(fy + 1.0f) - 1;  // floor, as fx, fy ≥ −1
  const float wx = fx - float(x0), wy = fy - float(y0);
  const size_t pw = size_t(width_ + 3);
  const float* row = padded_.data() + size_t(y0 + 1) * pw + size_t(x0 + 1);
  const float top = row[0] + (row[1] - row[0]) * wx;
  const float bottom = row[pw] + (row[pw + 1] - row[pw]) * wx;
  return top + (bottom - top) * wy;
}

template <bool kSkip>
float ShadowMarcher::march(glm::vec3 p, glm::vec3 light, int shadow_max) const {
  const glm::vec3 to_light = light - p;
  if (to_light.z <= 0.0f) return 0.0f;
  const float exit = std::min((top_ - p.z) / to_light.z, 1.0f);
  const glm::vec3 d = to_light * exit;
  const int steps = std::clamp(int(std::ceil(glm::length(glm::vec2(d)) / cell_)), 1, shadow_max);
  const float bias = 0.002f * top_ + 1e-6f;
  // Sample i sits at texel position p_t + (i / steps)·d_t, height p.z + (i / steps)·d.z.
  const glm::vec2 p_t(p.x / cell_, (aspect_ - p.y) / cell_), d_t(d.x / cell_, -d.y / cell_);
  const float inverse_steps = 1.0f / float(steps);
  const float far = std::numeric_limits<float>::infinity();
  for (int i = 1; i <= steps;) {
    const float f = float(i) * inverse_steps;
    const glm::vec2 t = p_t + f * d_t;
    const float z = p.z + f * d.z;
    if constexpr (kSkip) {
      // Tile of the sample (truncation is floor here: negative positions clamp to tile 0 anyway).
      constexpr float kInverseTile = 1.0f / float(kTile);
      const int tx = t.x <= 0.0f ? 0 : std::min(int(t.x * kInverseTile), tiles_x_ - 1);
      const int ty = t.y <= 0.0f ? 0 : std::min(int(t.y * kInverseTile), tiles_y_ - 1);
      if (z >= tile_max_[size_t(ty) * size_t(tiles_x_) + size_t(tx)] - bias) {
        // No sample can hit while the ray stays within a texel of this tile: a sample there reads only
        // texels the tile's maximum covers (it is taken over the tile grown by 2), and the ray only
        // rises. Border tiles reach out to infinity, where clamped lookups read them. Jump past that box.
        const float lo_x = tx == 0 ? -far : float(tx * kTile) - 1.0f;
        const float hi_x = tx == tiles_x_ - 1 ? far : float((tx + 1) * kTile) + 1.0f;
        const float lo_y = ty == 0 ? -far : float(ty * kTile) - 1.0f;
        const float hi_y = ty == tiles_y_ - 1 ? far : float((ty + 1) * kTile) + 1.0f;
        const glm::vec2 step = d_t * inverse_steps;
        float leave = far;  // the sample parameter (in steps from p) where the ray leaves the box
        if (step.x > 0.0f) leave = std::min(leave, (hi_x - p_t.x) / step.x);
        if (step.x < 0.0f) leave = std::min(leave, (lo_x - p_t.x) / step.x);
        if (step.y > 0.0f) leave = std::min(leave, (hi_y - p_t.y) / step.y);
        if (step.y < 0.0f) leave = std::min(leave, (lo_y - p_t.y) / step.y);
        if (!(leave < float(steps))) return 1.0f;  // it never leaves: every remaining sample clears
        i = std::max(i + 1, int(leave) + 1);       // leave > 0: truncation is floor
        continue;
      }
    }
    if (z < height_at_texel(t) - bias) return 0.0f;
    ++i;
  }
  return 1.0f;
}

float ShadowMarcher::visibility(glm::vec3 p, glm::vec3 light, int shadow_max) const {
  return march<true>(p, light, shadow_max);
}

float ShadowMarcher::visibility_plain(glm::vec3 p, glm::vec3 light, int shadow_max) const {
  return march<false>(p, light, shadow_max);
}

}  // namespace relievo
