#include "render/shadow_march.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace relievo {

namespace {

// The map repeated at its border: one texel before and two after on each axis.
std::vector<float> pad(const Image<float>& image) {
  const int pw = image.width + 3;
  std::vector<float> padded(size_t(pw) * size_t(image.height + 3));
  for (int y = 0; y < image.height + 3; ++y)
    for (int x = 0; x < pw; ++x) padded[size_t(y) * size_t(pw) + size_t(x)] = image.clamped(x - 1, y - 1);
  return padded;
}

// The next pyramid level: [1 3 3 1] / 8 over each pair of texels and its two neighbours (clamped), per
// axis, so level texel k is centred between texels 2k and 2k + 1 of the level below.
Image<float> half(const Image<float>& image) {
  const int w = (image.width + 1) / 2, h = (image.height + 1) / 2;
  const auto filter = [](float a, float b, float c, float d) { return 0.125f * (a + d) + 0.375f * (b + c); };
  Image<float> rows(w, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int k = 0; k < w; ++k)
      rows(k, y) = filter(image.clamped(2 * k - 1, y), image.clamped(2 * k, y), image.clamped(2 * k + 1, y),
                          image.clamped(2 * k + 2, y));
  Image<float> out(w, h);
  for (int k = 0; k < h; ++k)
    for (int x = 0; x < w; ++x)
      out(x, k) = filter(rows.clamped(x, 2 * k - 1), rows.clamped(x, 2 * k), rows.clamped(x, 2 * k + 1),
                         rows.clamped(x, 2 * k + 2));
  return out;
}

}  // namespace

int low_pass_level_count(int width, int height, float light_size) {
  const float reach = light_size * std::hypot(float(width), float(height));
  int count = 1, side = std::min(width, height);
  while (count < kLowPassMaxLevels && float(1 << (count - 1)) < reach && side >= 2) {
    side = (side + 1) / 2;
    ++count;
  }
  return count;
}

std::vector<Image<float>> low_pass_pyramid(const Image<float>& heights, int count) {
  std::vector<Image<float>> levels{heights};
  while (int(levels.size()) < count && std::min(levels.back().width, levels.back().height) >= 2)
    levels.push_back(half(levels.back()));
  return levels;
}

ShadowMarcher::ShadowMarcher(const Image<float>& heights, float cell, float aspect, float top,
                             float light_size)
    : width_(heights.width),
      height_(heights.height),
      cell_(cell),
      aspect_(aspect),
      top_(top),
      light_size_(std::max(light_size, 0.0f)) {
  tiles_x_ = (width_ + kTile - 1) / kTile;
  tiles_y_ = (height_ + kTile - 1) / kTile;
  const std::vector<Image<float>> pyramid =
      low_pass_pyramid(heights, low_pass_level_count(width_, height_, light_size_));
  for (size_t l = 0; l < pyramid.size(); ++l) {
    Level& added = levels_.emplace_back();
    added.width = pyramid[l].width;
    added.height = pyramid[l].height;
    added.inverse_scale = std::ldexp(1.0f, -int(l));
    added.padded = pad(pyramid[l]);
  }
  add_bounds();
}

void ShadowMarcher::add_bounds() {
  const size_t tiles = size_t(tiles_x_) * size_t(tiles_y_);
  for (Level& level : levels_) {
    const size_t pw = size_t(level.width + 3);
    // A sample within one map texel of tile (tx, ty) lies in [tx·kTile − 1, (tx + 1)·kTile + 1] (map
    // texels) and reads the level texels x0 = ⌊t / 2^ℓ − ½⌋ and x0 + 1, clamped to the level.
    const auto range = [&](int tile, int size, int* lo, int* hi) {
      const float from = float(tile * kTile - 1) * level.inverse_scale - 0.5f;
      const float to = float((tile + 1) * kTile + 1) * level.inverse_scale - 0.5f;
      *lo = std::clamp(int(std::floor(from)), 0, size - 1);
      *hi = std::clamp(int(std::floor(to)) + 1, 0, size - 1);
    };
    level.bound.assign(tiles, -std::numeric_limits<float>::infinity());
    for (int ty = 0; ty < tiles_y_; ++ty)
      for (int tx = 0; tx < tiles_x_; ++tx) {
        int x0, x1, y0, y1;
        range(tx, level.width, &x0, &x1);
        range(ty, level.height, &y0, &y1);
        float m = -std::numeric_limits<float>::infinity();
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) m = std::max(m, level.padded[size_t(y + 1) * pw + size_t(x + 1)]);
        level.bound[size_t(ty) * size_t(tiles_x_) + size_t(tx)] = m;
      }
  }
  for (size_t l = levels_.size() - 1; l-- > 0;)
    for (size_t k = 0; k < tiles; ++k) levels_[l].bound[k] = std::max(levels_[l].bound[k], levels_[l + 1].bound[k]);
}

float ShadowMarcher::bound(int tx, int ty, float level) const {
  return levels_[size_t(level)].bound[size_t(ty) * size_t(tiles_x_) + size_t(tx)];
}

float ShadowMarcher::level_at(float s) const {
  const float radius = light_size_ * s;
  if (!(radius > 1.0f)) return 0.0f;
  // log2 interpolated linearly between powers of two: for 2^ℓ ≤ radius < 2^(ℓ+1), ℓ + radius / 2^ℓ − 1,
  // read off the float's exponent and mantissa.
  uint32_t bits;
  std::memcpy(&bits, &radius, sizeof bits);
  const int exponent = int(bits >> 23) - 127;  // radius > 1: a normal positive float
  const uint32_t mantissa_bits = (bits & 0x007fffffu) | 0x3f800000u;
  float mantissa;
  std::memcpy(&mantissa, &mantissa_bits, sizeof mantissa);
  return std::min(float(exponent) + (mantissa - 1.0f), float(levels_.size() - 1));
}

float ShadowMarcher::level_height(const Level& level, glm::vec2 texel) const {
  // Beyond half a texel outside the level both taps clamp to the border texel: clamp the position there,
  // then the padded copy needs no per-tap clamping. At the far clamp (fx = width) the second tap has weight
  // zero but is still read: the copy has two border columns and rows on the far side for it.
  const glm::vec2 t = texel * level.inverse_scale;
  const float fx = std::clamp(t.x, -0.5f, float(level.width) + 0.5f) - 0.5f;
  const float fy = std::clamp(t.y, -0.5f, float(level.height) + 0.5f) - 0.5f;
  const int x0 = int(fx + 1.0f) - 1, y0 = int(fy + 1.0f) - 1;  // floor, as fx, fy ≥ −1
  const float wx = fx - float(x0), wy = fy - float(y0);
  const size_t pw = size_t(level.width + 3);
  const float* row = level.padded.data() + size_t(y0 + 1) * pw + size_t(x0 + 1);
  const float top = row[0] + (row[1] - row[0]) * wx;
  const float bottom = row[pw] + (row[pw + 1] - row[pw]) * wx;
  return top + (bottom - top) * wy;
}

float ShadowMarcher::occluder_height(glm::vec2 t, float s) const {
  return height_at_level(t, level_at(s));
}

float ShadowMarcher::height_at_level(glm::vec2 t, float level) const {
  const int l = int(level);
  const float h = level_height(levels_[size_t(l)], t);
  const float blend = level - float(l);
  if (!(blend > 0.0f)) return h;
  return h + (level_height(levels_[size_t(l) + 1], t) - h) * blend;
}

float ShadowMarcher::height_at_texel(glm::vec2 t) const {
  return level_height(levels_.front(), t);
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
  const float reach = glm::length(d_t);  // texels from p to the last sample
  const bool sized = levels_.size() > 1;
  for (int i = 1; i <= steps;) {
    const float f = float(i) * inverse_steps;
    const glm::vec2 t = p_t + f * d_t;
    const float z = p.z + f * d.z;
    const float level = sized ? level_at(f * reach) : 0.0f;
    if constexpr (kSkip) {
      // Tile of the sample (truncation is floor here: negative positions clamp to tile 0 anyway).
      constexpr float kInverseTile = 1.0f / float(kTile);
      const int tx = t.x <= 0.0f ? 0 : std::min(int(t.x * kInverseTile), tiles_x_ - 1);
      const int ty = t.y <= 0.0f ? 0 : std::min(int(t.y * kInverseTile), tiles_y_ - 1);
      if (z >= bound(tx, ty, level) - bias) {
        // No sample can hit while the ray stays within a texel of this tile: a sample there reads only
        // texels the tile's bound covers, and the ray only rises. Border tiles reach out to infinity, where clamped lookups read them. Jump past that box.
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
    if (z < (sized ? height_at_level(t, level) : height_at_texel(t)) - bias) return 0.0f;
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
